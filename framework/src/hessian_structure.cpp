#include "columba/hessian_structure.hpp"

namespace columba {

HessianStructure::~HessianStructure() = default;

const HessianStructure* hessian_structure(const Problem& problem) {
  return dynamic_cast<const HessianStructure*>(&problem);
}

}  // namespace columba
