#include "columba/path.hpp"

#include "columba/error.hpp"

namespace columba {

PathForm::~PathForm() = default;

double PathForm::vertex_cost(ConstVectorRef) const {
  throw Error("this path form does not decompose its cost into vertex terms");
}

double PathForm::segment_cost(ConstVectorRef, ConstVectorRef) const {
  throw Error("this path form does not decompose its cost into segment terms");
}

}  // namespace columba
