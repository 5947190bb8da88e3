#include "ipopt_solver.hpp"

#include <dlfcn.h>

#include <coin/IpIpoptApplication.hpp>
#include <limits>
#include <mutex>
#include <sstream>

#include "columba/error.hpp"
#include "columba/hessian_structure.hpp"
#include "nlp.hpp"

namespace columba::ipopt {
namespace {

const char* to_string(MuStrategy strategy) {
  return strategy == MuStrategy::adaptive ? "adaptive" : "monotone";
}

const char* to_string(HessianChoice choice) {
  switch (choice) {
    case HessianChoice::differences:
      return "differences";
    case HessianChoice::limited_memory:
      return "limited-memory";
    case HessianChoice::automatic:
      break;
  }
  return "auto";
}

// IPOPT factorises with MUMPS, which calls BLAS. Debian's sequential MUMPS has no OpenMP, but
// libblas.so.3 may be a threaded OpenBLAS (update-alternatives), which starts a thread per core
// for large products: beside the run's own thread pool that oversubscribes the cores, and a
// refiner's time would depend on the machine's load. One BLAS thread keeps IPOPT on the thread
// that runs it. The call is looked up rather than linked, so any other BLAS needs nothing; it is
// process-wide, hence once.
void limit_blas_threads() {
  static const bool limited = [] {
    using SetThreads = void (*)(int);
    auto* set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    if (set != nullptr) set(1);
    return true;
  }();
  static_cast<void>(limited);
}

class IpoptOptions {
 public:
  IpoptOptions(Ipopt::IpoptApplication& app, std::string solver)
      : options_(*app.Options()), solver_(std::move(solver)) {}
  IpoptOptions& set(const std::string& key, double value) {
    return check(options_.SetNumericValue(key, value), key);
  }
  IpoptOptions& set(const std::string& key, std::int64_t value) {
    return check(options_.SetIntegerValue(key, static_cast<Ipopt::Index>(value)), key);
  }
  IpoptOptions& set(const std::string& key, const std::string& value) {
    return check(options_.SetStringValue(key, value), key);
  }

 private:
  IpoptOptions& check(bool accepted, const std::string& key) {
    if (!accepted) throw Error(solver_ + ": IPOPT refused its option '" + key + "'");
    return *this;
  }
  Ipopt::OptionsList& options_;
  std::string solver_;
};

void configure(Ipopt::IpoptApplication& app, const Settings& s, bool differences,
               Context& context) {
  IpoptOptions options(app, "ipopt");
  options.set("tol", s.tol)
      .set("acceptable_tol", s.acceptable_tol)
      .set("acceptable_iter", s.acceptable_iter)
      .set("acceptable_obj_change_tol", s.acceptable_obj_change_tol)
      .set("max_iter", s.max_iter)
      .set("hessian_approximation", std::string(differences ? "exact" : "limited-memory"))
      .set("limited_memory_max_history", s.limited_memory_max_history)
      .set("mu_strategy", std::string(to_string(s.mu_strategy)))
      .set("mu_init", s.mu_init)
      .set("linear_solver", s.linear_solver)
      .set("print_level", s.print_level)
      .set("sb", std::string("yes"))  // IPOPT's banner, printed at any print_level otherwise
      .set("bound_relax_factor", 0.0);
  if (context.budget().seconds)
    options.set("max_cpu_time",
                std::max(1e-3, *context.budget().seconds - context.evaluator().elapsed_seconds()));
}

StopReason stop_reason(Ipopt::ApplicationReturnStatus status, const ProblemNlp& nlp) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Feasible_Point_Found:
      return StopReason::converged;
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return StopReason::roundoff_limited;
    case Ipopt::Maximum_Iterations_Exceeded:
      return StopReason::iterations;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return StopReason::seconds;
    case Ipopt::User_Requested_Stop:
      return StopReason::observer;
    case Ipopt::Invalid_Option:
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Insufficient_Memory:
    case Ipopt::Internal_Error:
    case Ipopt::Unrecoverable_Exception:
    case Ipopt::NonIpopt_Exception_Thrown:
      throw Error("ipopt: IPOPT failed (status " + std::to_string(static_cast<int>(status)) + ")");
    default:
      break;
  }
  // A callback the adapter refused (a spent budget) ends some runs in a failed line search or
  // restoration; the budget is the reason, which Context::finish then names.
  return nlp.interrupted() ? StopReason::observer : StopReason::failure;
}

// Debian's IPOPT 3.11 factorises with the sequential MUMPS, whose stand-in for MPI keeps global
// state: two solves at once in one process (a campaign's parallel runs) corrupt each other's
// memory. IPOPT 3.14 locks MUMPS itself; here every solve takes this lock, so parallel runs
// queue for the refiner and give the bits they give alone.
std::mutex& mumps_lock() {
  static std::mutex lock;
  return lock;
}

}  // namespace

OptionSet IpoptSolver::options() {
  OptionSet set;
  set.real("tol", 1e-8, Range::above(0.0),
           "IPOPT's tol: converged when the scaled optimality error is below this")
      .real("acceptable_tol", 1e-6, Range::above(0.0),
            "IPOPT's acceptable_tol: an iteration is acceptable when its scaled optimality "
            "error is below this (and the acceptable_* tests below hold)")
      .integer("acceptable_iter", 15, 0, 1e9,
               "IPOPT's acceptable_iter: stop after this many acceptable iterations in a row "
               "(0: never on acceptable iterations)")
      .real("acceptable_obj_change_tol", 1e20, 0.0, std::nullopt,
            "IPOPT's acceptable_obj_change_tol: an iteration is acceptable only if the "
            "objective changed by less than this, relative to max(1, |f|)")
      .integer("max_iter", 3000, 0, 1e9, "IPOPT's max_iter: at most this many iterations")
      .choice("hessian_approximation", HessianChoice::automatic,
              {{"auto", HessianChoice::automatic},
               {"differences", HessianChoice::differences},
               {"limited-memory", HessianChoice::limited_memory}},
              "the Lagrangian's Hessian: differences of its gradient (a few evaluations per "
              "iteration where the problem lists its sparsity, n where not), IPOPT's "
              "limited-memory L-BFGS, or auto: differences where the problem lists the sparsity")
      .integer("limited_memory_max_history", 6, 0, 1000,
               "IPOPT's limited_memory_max_history: L-BFGS pairs kept")
      .choice("mu_strategy", MuStrategy::monotone,
              {{"monotone", MuStrategy::monotone}, {"adaptive", MuStrategy::adaptive}},
              "IPOPT's mu_strategy: how the barrier parameter falls (Fiacco-McCormick monotone, "
              "or adaptive)")
      .real("mu_init", 0.1, Range::above(0.0),
            "IPOPT's mu_init: the first barrier parameter (monotone); smaller stays nearer a "
            "good start")
      .choice("linear_solver", "mumps", {"mumps"},
              "IPOPT's linear_solver for the KKT systems; the Debian build has MUMPS only")
      .integer("print_level", 0, 0, 12,
               "IPOPT's print_level: 0 prints nothing, 5 IPOPT's iteration table (to standard "
               "output)")
      .real("constraint_margin", 1e-6, 0.0, std::nullopt,
            "constraints reach IPOPT as g + margin <= 0, so its answers pass the problem's exact "
            "feasibility test");
  return set;
}

IpoptSolver::IpoptSolver(const Options& options) {
  settings_.tol = options.real("tol");
  settings_.acceptable_tol = options.real("acceptable_tol");
  settings_.acceptable_iter = options.integer("acceptable_iter");
  settings_.acceptable_obj_change_tol = options.real("acceptable_obj_change_tol");
  settings_.max_iter = options.integer("max_iter");
  settings_.hessian = options.choice<HessianChoice>("hessian_approximation");
  settings_.limited_memory_max_history = options.integer("limited_memory_max_history");
  settings_.mu_strategy = options.choice<MuStrategy>("mu_strategy");
  settings_.mu_init = options.real("mu_init");
  settings_.linear_solver = options.text("linear_solver");
  settings_.print_level = options.integer("print_level");
  settings_.constraint_margin = options.real("constraint_margin");
}

std::string IpoptSolver::extra_info() const {
  std::ostringstream out;
  out << name() << ", tol = " << settings_.tol << ", acceptable_tol = " << settings_.acceptable_tol
      << ", acceptable_iter = " << settings_.acceptable_iter
      << ", acceptable_obj_change_tol = " << settings_.acceptable_obj_change_tol
      << ", max_iter = " << settings_.max_iter
      << ", hessian_approximation = " << to_string(settings_.hessian)
      << ", limited_memory_max_history = " << settings_.limited_memory_max_history
      << ", mu_strategy = " << to_string(settings_.mu_strategy)
      << ", mu_init = " << settings_.mu_init << ", linear_solver = " << settings_.linear_solver
      << ", constraint_margin = " << settings_.constraint_margin;
  return out.str();
}

Requirements IpoptSolver::requirements() const {
  Requirements needs;
  needs.start = true;
  return needs;
}

bool IpoptSolver::use_constraints(const Problem& problem) const {
  if (problem.has_constraints() && problem.has_constraint_derivatives()) return true;
  if (problem.has_gradient()) return false;
  throw usage_error(
      "solver 'ipopt' needs derivatives of a constrained form or a gradient, which "
      "problem '" +
      problem.name() + "' does not provide");
}

std::unique_ptr<DifferenceHessian> IpoptSolver::difference_hessian(const Problem& problem) const {
  const HessianStructure* structure = hessian_structure(problem);
  std::vector<JacobianEntry> lower;
  if (structure != nullptr) {
    lower = structure->lagrangian_hessian_structure();
    check_hessian_structure(problem, lower);
  }
  const bool listed = !lower.empty();
  if (settings_.hessian == HessianChoice::limited_memory ||
      (settings_.hessian == HessianChoice::automatic && !listed))
    return nullptr;
  return std::make_unique<DifferenceHessian>(std::move(lower), problem.dimension());
}

Result IpoptSolver::solve(const Problem& problem, const std::vector<Vector>& start,
                          Context& context) {
  const bool constrained = use_constraints(problem);
  if (start.empty())
    throw usage_error("solver 'ipopt' needs a start point for problem '" + problem.name() + "'");
  Vector x = problem.bounds().clamp(constrained ? problem.canonical_point(start.front())
                                                : Vector(start.front()));
  limit_blas_threads();
  std::unique_ptr<DifferenceHessian> hessian = difference_hessian(problem);
  const std::lock_guard<std::mutex> one_solve_at_a_time(mumps_lock());
  const Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication();
  configure(*app, settings_, hessian != nullptr, context);
  // An empty stream, not Initialize()'s default: that reads ./ipopt.opt, which would let a file
  // in the working directory change a run.
  std::istringstream no_options_file;
  if (app->Initialize(no_options_file) != Ipopt::Solve_Succeeded)
    throw Error("ipopt: IPOPT could not start (its options were refused)");
  auto* nlp = new ProblemNlp(problem, context, constrained, settings_.constraint_margin,
                             std::move(x), std::move(hessian));
  const Ipopt::SmartPtr<Ipopt::TNLP> owner = nlp;
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(owner);
  nlp->rethrow_if_failed();
  return context.finish(stop_reason(status, *nlp));
}

}  // namespace columba::ipopt
