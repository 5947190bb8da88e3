#include "columba/batch_form.hpp"

namespace columba {

BatchForm::~BatchForm() = default;

const BatchForm* batch_form(const Problem& problem) {
  return dynamic_cast<const BatchForm*>(&problem);
}

}  // namespace columba
