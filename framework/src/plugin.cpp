#include "columba/plugin.hpp"

namespace columba {

const char* to_string(ComponentKind kind) {
  return kind == ComponentKind::problem ? "problem" : "solver";
}

}  // namespace columba
