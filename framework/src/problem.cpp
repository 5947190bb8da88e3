#include "columba/problem.hpp"

#include <string>

#include "columba/error.hpp"
#include "columba/hessian_structure.hpp"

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

std::vector<JacobianEntry> Problem::constraint_jacobian_structure() const {
  if (!has_constraint_derivatives())
    throw Error("problem '" + name() + "' has no derivatives of its constrained form");
  const Eigen::Index m = constraint_count(), n = dimension();
  std::vector<JacobianEntry> structure;
  structure.reserve(static_cast<std::size_t>(m * n));
  for (Eigen::Index row = 0; row < m; ++row)
    for (Eigen::Index column = 0; column < n; ++column) structure.push_back({row, column});
  return structure;
}

ConstrainedValue Problem::evaluate_constrained_with_sparse_jacobian(ConstVectorRef x,
                                                                    VectorRef constraints,
                                                                    VectorRef objective_gradient,
                                                                    VectorRef values) const {
  if (has_sparse_constraint_jacobian())
    throw Error("problem '" + name() +
                "' says it has a sparse constraint Jacobian but does not evaluate one "
                "(evaluate_constrained_with_sparse_jacobian is not overridden)");
  const Eigen::Index m = constraint_count(), n = dimension();
  if (values.size() != m * n)
    throw Error("problem '" + name() + "': the sparse Jacobian values have " +
                std::to_string(values.size()) + " entries, the dense structure has " +
                std::to_string(m * n));
  // The default structure is every entry, row-major: the dense buffer's own layout.
  return evaluate_constrained_with_derivatives(x, constraints, objective_gradient, values.data());
}

namespace {

// The contract both sparsity lists share: entries inside rows x columns, sorted by row then
// column, without duplicates, and for a Hessian's lower triangle row >= column.
void check_structure(const Problem& problem, const std::vector<JacobianEntry>& structure,
                     const std::string& what, Eigen::Index rows, Eigen::Index columns,
                     bool lower_triangle) {
  for (std::size_t k = 0; k < structure.size(); ++k) {
    const JacobianEntry& e = structure[k];
    std::string fault;
    if (e.row < 0 || e.row >= rows || e.column < 0 || e.column >= columns) {
      fault =
          "lies outside the " + std::to_string(rows) + " x " + std::to_string(columns) + " " + what;
    } else if (lower_triangle && e.column > e.row) {
      fault = "lies above the diagonal: list the lower triangle (row >= column)";
    } else if (k > 0) {
      const JacobianEntry& p = structure[k - 1];
      if (e == p) fault = "repeats the entry before it";
      if (e.row < p.row || (e.row == p.row && e.column < p.column))
        fault = "comes after (" + std::to_string(p.row) + ", " + std::to_string(p.column) +
                "): entries must be sorted by row, then column";
    }
    if (!fault.empty())
      throw Error("problem '" + problem.name() + "': " + what + " entry " + std::to_string(k) +
                  " (" + std::to_string(e.row) + ", " + std::to_string(e.column) + ") " + fault);
  }
}

}  // namespace

void check_jacobian_structure(const Problem& problem, const std::vector<JacobianEntry>& structure) {
  check_structure(problem, structure, "constraint Jacobian", problem.constraint_count(),
                  problem.dimension(), false);
}

void check_hessian_structure(const Problem& problem, const std::vector<JacobianEntry>& structure) {
  check_structure(problem, structure, "Lagrangian Hessian", problem.dimension(),
                  problem.dimension(), true);
}

Vector Problem::import_point(const nlohmann::json&) const {
  throw usage_error("problem '" + name() + "' cannot import a point from a description; give the " +
                    "decision vector instead");
}

nlohmann::json Problem::report(ConstVectorRef x) const { return {{"cost", evaluate(x)}}; }

}  // namespace columba
