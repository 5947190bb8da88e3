#pragma once
// The Problem contract: box bounds and a pure, thread-safe cost to minimise, plus optional
// capabilities a solver may ask for (gradient, least-squares form, constrained form, path form,
// report, best known cost).
//
// Capabilities are detected, not demanded: a problem without a gradient is still a full problem,
// and a solver that needs one is refused before the run with a message naming what is missing.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "columba/export.hpp"
#include "columba/types.hpp"

namespace columba {

class PathForm;

struct Bounds {
  Vector lower;
  Vector upper;

  Eigen::Index dimension() const { return lower.size(); }
  bool contains(ConstVectorRef x) const;
  Vector clamp(ConstVectorRef x) const;
};

// One entry of a sparse constraint Jacobian: ∂g_row/∂x_column.
struct JacobianEntry {
  Eigen::Index row = 0;
  Eigen::Index column = 0;
  friend bool operator==(const JacobianEntry&, const JacobianEntry&) = default;
};

// One evaluation of a constrained form: the objective f(x) and, from the same pass, the problem's
// cost evaluate(x) (f plus whatever penalty the problem adds for a violation).
struct ConstrainedValue {
  double objective = 0.0;
  double cost = 0.0;
};

class COLUMBA_EXPORT Problem {
 public:
  virtual ~Problem();

  virtual std::string name() const = 0;
  // A human summary of the instance ("rastrigin, dim = 30"); pagmo's get_extra_info().
  virtual std::string extra_info() const { return name(); }
  virtual const Bounds& bounds() const = 0;
  Eigen::Index dimension() const { return bounds().dimension(); }

  // The cost at x. Must be pure and safe to call from several threads at once; should not
  // allocate (it is the hot path of every solver). x always has dimension() entries.
  virtual double evaluate(ConstVectorRef x) const = 0;

  // True when +inf is a legitimate cost (an infeasible point). Otherwise the evaluator treats a
  // NaN or infinite cost as a bug in the problem and stops the run with an error.
  virtual bool may_return_infinity() const { return false; }

  // --- Gradient (optional) ---
  virtual bool has_gradient() const { return false; }
  // Returns the cost and writes dJ/dx into gradient (size dimension()): every entry, since the
  // buffer arrives as the caller left it (a solver's own array), not zeroed. Called only when
  // has_gradient(); the default throws.
  virtual double evaluate_with_gradient(ConstVectorRef x, VectorRef gradient) const;

  // --- Least-squares form (optional), for Gauss-Newton methods such as Ceres' LM ---
  // A fixed number of residuals r(x) whose sum of squares is the cost (or a documented smooth
  // surrogate of it, e.g. squared hinges for penalties).
  virtual bool has_least_squares() const { return false; }
  virtual Eigen::Index residual_count() const { return 0; }
  // Writes r(x) (size residual_count()) and, when jacobian is not null, dr/dx into the
  // residual_count() x dimension() row-major buffer it points to (Ceres' own layout, so the Ceres
  // plugin passes its buffer straight through). The buffer is not zeroed: write every entry,
  // zeros included. Thread-safe like evaluate(). The default throws.
  virtual void residuals(ConstVectorRef x, VectorRef residuals, double* jacobian) const;

  // --- Constrained form (optional): minimise f(x) subject to g_i(x) <= 0, i = 1..m ---
  // evaluate() stays the problem's cost (typically f plus a penalty on the violation), so every
  // solver still runs on it; constrained solvers (NLopt's SLSQP, MMA, COBYLA; the swarms'
  // feasibility rules) see f and g apart. x is feasible when every g_i(x) <=
  // constraint_tolerance(). Called only when has_constraints(); the defaults throw.
  virtual bool has_constraints() const { return false; }
  virtual Eigen::Index constraint_count() const { return 0; }
  virtual double constraint_tolerance() const { return 0.0; }
  // Writes g(x) into constraints (size constraint_count()) and returns f(x) and the cost.
  // Thread-safe like evaluate().
  virtual ConstrainedValue evaluate_constrained(ConstVectorRef x, VectorRef constraints) const;
  // The same, with ∇f into objective_gradient (size dimension()) and ∂g/∂x into the
  // constraint_count() x dimension() row-major buffer `jacobian` points to (NLopt's layout).
  // Neither arrives zeroed (the NLopt plugin reuses one buffer, which holds the previous point's
  // values): write every entry, zeros included. Called only when has_constraint_derivatives().
  virtual bool has_constraint_derivatives() const { return false; }
  virtual ConstrainedValue evaluate_constrained_with_derivatives(ConstVectorRef x,
                                                                 VectorRef constraints,
                                                                 VectorRef objective_gradient,
                                                                 double* jacobian) const;
  // The sparse Jacobian of g, for large problems whose Jacobian is mostly zeros (uav_path's is
  // banded: a row touches the waypoints of one or two segments); interior-point refiners (IPOPT)
  // factorise it as a sparse matrix. Every problem with has_constraint_derivatives() can be asked
  // for it: the defaults list every entry and copy the dense evaluation, so a solver never needs
  // two code paths. has_sparse_constraint_jacobian() is true when the problem lists its own
  // nonzeros (override the two calls below); false, the default, when only the dense defaults
  // stand behind them, which fill all m·n entries per evaluation.
  virtual bool has_sparse_constraint_jacobian() const { return false; }
  // The entries of ∂g/∂x that may be nonzero anywhere in the bounds, sorted by row then column,
  // without duplicates, rows < constraint_count(), columns < dimension()
  // (check_jacobian_structure() tests all that). Called once per solve: it fixes the layout of
  // every values call below. An entry may be zero at some x; a nonzero outside it is a bug in the
  // problem. The default lists every entry, row-major.
  virtual std::vector<JacobianEntry> constraint_jacobian_structure() const;
  // Writes g into constraints, ∇f into objective_gradient (size dimension()) and the Jacobian's
  // values at the structure's entries, in its order, into values (size: the structure's), and
  // returns f and the cost. Thread-safe like evaluate(); should not allocate. The default's
  // structure is the dense row-major layout, so it calls evaluate_constrained_with_derivatives()
  // with values as the Jacobian buffer.
  virtual ConstrainedValue evaluate_constrained_with_sparse_jacobian(ConstVectorRef x,
                                                                     VectorRef constraints,
                                                                     VectorRef objective_gradient,
                                                                     VectorRef values) const;
  // A point with the same cost as x in the form a local constrained solve should start from:
  // uav_path sorts its waypoints along the track, so that the order constraints hold at the
  // start. The default returns x.
  virtual Vector canonical_point(ConstVectorRef x) const { return x; }

  // --- Path form (optional), for planners: see columba/path.hpp ---
  // Not null when the decision vector encodes a path; owned by the problem, alive as long as it.
  virtual const PathForm* path_form() const { return nullptr; }

  // --- Reporting (optional) ---
  // Problem-specific metrics of a point; the default gives {"cost": evaluate(x)}.
  virtual nlohmann::json report(ConstVectorRef x) const;
  // Converts a problem-specific description of a point into the decision vector, so that a user
  // can score a point they already have in their own terms. `columba evaluate --waypoints
  // FILE.csv` calls it with {"waypoints": [[x, y, z], ...]}, the file's vertices in world
  // coordinates; a problem defines what else it accepts. Of the bundled problems only uav_path
  // imports (exactly W waypoints, start and goal excluded); the benchmarks, the constrained
  // problems and spso_uav take their decision vector (`--x`). Throw a usage_error naming the
  // expected form for a description you refuse. The default refuses every description.
  virtual bool can_import() const { return false; }
  virtual Vector import_point(const nlohmann::json& description) const;

  // The best cost known for this instance (a benchmark's optimum, a map's best known path).
  virtual std::optional<double> best_known_cost() const { return std::nullopt; }
};

// Throws an Error naming the problem and the first offending entry unless structure is sorted by
// row then column, has no duplicates and lies inside constraint_count() x dimension().
COLUMBA_EXPORT void check_jacobian_structure(const Problem& problem,
                                             const std::vector<JacobianEntry>& structure);

}  // namespace columba
