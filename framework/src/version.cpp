#include "columba/version.hpp"

namespace columba {

const char* version() { return COLUMBA_VERSION_STRING; }

}  // namespace columba
