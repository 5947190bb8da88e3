#include "columba/problem.hpp"

#include "columba/error.hpp"

namespace columba {

Problem::~Problem() = default;

bool Bounds::contains(ConstVectorRef x) const {
  return x.size() == lower.size() && (x.array() >= lower.array()).all() &&
         (x.array() <= upper.array()).all();
}

Vector Bounds::clamp(ConstVectorRef x) const { return x.cwiseMax(lower).cwiseMin(upper); }

double Problem::evaluate_with_gradient(ConstVectorRef, VectorRef) const {
  throw Error("problem '" + name() + "' has no gradient");
}

void Problem::residuals(ConstVectorRef, VectorRef, double*) const {
  throw Error("problem '" + name() + "' has no least-squares form");
}

ConstrainedValue Problem::evaluate_constrained(ConstVectorRef, VectorRef) const {
  throw Error("problem '" + name() + "' has no constrained form");
}

ConstrainedValue Problem::evaluate_constrained_with_derivatives(ConstVectorRef, VectorRef,
                                                                VectorRef, double*) const {
  throw Error("problem '" + name() + "' has no derivatives of its constrained form");
}

Vector Problem::import_point(const nlohmann::json&) const {
  throw usage_error("problem '" + name() + "' cannot import a point from a description; give the " +
                    "decision vector instead");
}

nlohmann::json Problem::report(ConstVectorRef x) const { return {{"cost", evaluate(x)}}; }

}  // namespace columba
