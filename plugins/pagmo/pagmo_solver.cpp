#include "pagmo_solver.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <pagmo/algorithms/cstrs_self_adaptive.hpp>
#include <pagmo/population.hpp>
#include <sstream>

#include "columba/context.hpp"
#include "columba/error.hpp"
#include "columba/memory.hpp"
#include "link.hpp"

namespace columba::pagmo {

namespace {

namespace pg = ::pagmo;

// Without an evaluation budget a run is planned as the paper's: 150 x 200 = 30 000 evaluations.
constexpr std::int64_t kPlannedEvaluations = 30000;
constexpr double kMaxLength = std::numeric_limits<unsigned>::max();

std::string length_doc(const Algorithm& algorithm) {
  switch (algorithm.schedule) {
    case Schedule::annealing:
      return "evaluations per range adjustment, over D (pagmo's default 20); unset: sized to the "
             "run's evaluation budget (30 000 evaluations without one)";
    case Schedule::compass:
      return "most evaluations; unset: the run's evaluation budget less the initial population "
             "(30 000 in all without one)";
    default:
      return "generations; unset: as many as the run's evaluation budget pays for (30 000 "
             "evaluations without one)";
  }
}

// pagmo's messages carry the throwing function and file before "what: "; the user needs the what.
std::string pagmo_message(const std::exception& e) {
  const std::string text = e.what();
  const auto what = text.rfind("what: ");
  return what == std::string::npos ? text : text.substr(what + 6);
}

std::string related(const char* option, std::int64_t value, std::int64_t population) {
  return "options '" + std::string(option) + "' = " + std::to_string(value) +
         " and 'population' = " + std::to_string(population) + ": ";
}

// The ranges that depend on the population, checked before any run: outside them pagmo reads
// past its vectors (a crash without a message) or builds a topology larger than the swarm.
void check_related_options(const Algorithm& algorithm, const Options& options,
                           std::int64_t population) {
  if (algorithm.name == "gaco" && options.integer("ker") > population)
    throw usage_error(related("ker", options.integer("ker"), population) + "ker must be in [2, " +
                      std::to_string(population) + "] (gaco's archive is part of the population)");
  if (algorithm.name != "pso" && algorithm.name != "pso_gen") return;
  const std::int64_t param = options.integer("neighb_param");
  const std::int64_t type = options.integer("neighb_type");
  if (type == 2 && (param < 2 || param / 2 > population))
    throw usage_error(related("neighb_param", param, population) +
                      "with neighb_type = 2 (lbest) neighb_param must be in [2, " +
                      std::to_string(2 * population + 1) +
                      "] (the ring's radius neighb_param / 2 is at most the swarm)");
  if (type == 4 && param > population)
    throw usage_error(related("neighb_param", param, population) +
                      "with neighb_type = 4 (adaptive random) neighb_param must be in [1, " +
                      std::to_string(population) + "] (each particle informs at most the swarm)");
}

// The bytes a run's population takes in pagmo, before it is built: the population's decision
// and fitness vectors (each a heap block of its own), the batch the evaluator receives and the
// copies the algorithms keep (the sampled individuals, the previous generation), four in all,
// and a swarm's topology (pso, pso_gen: indices of each particle's neighbours).
double population_bytes(const Algorithm& algorithm, const Options& options, std::int64_t population,
                        std::int64_t dimension, std::int64_t fitness) {
  constexpr double kVectorOverhead = 2 * (24 + 16);  // two std::vectors: header and heap block
  const auto n = static_cast<double>(population);
  double bytes = 4 * n * (8.0 * static_cast<double>(dimension + fitness) + kVectorOverhead);
  if (algorithm.name == "pso" || algorithm.name == "pso_gen") {
    const std::int64_t type = options.integer("neighb_type");
    const auto param = static_cast<double>(options.integer("neighb_param"));
    double links = 4 * n;                                                // von Neumann
    if (type == 1) links = options.integer("variant") == 6 ? n * n : 0;  // FIPS: everyone
    if (type == 2 || type == 4) links = n * (param + 1);
    bytes += 8 * links + n * kVectorOverhead / 2;
  }
  return bytes;
}

// What pagmo computes per generation between two of its evaluations, in elementary operations,
// where no budget can stop it, and what that work is: cmaes samples each individual with the
// product sigma B D z, whose matrices pagmo multiplies first (2 D^3 each); xnes sums N outer
// products (2 N D^2); gaco compares every pair of its archive in every coordinate (ker^2 D / 2);
// a pso topology of K links per particle is built and scanned (N K). The rest is O(N D).
struct Work {
  double operations = 0;
  const char* why = "";
};

Work work_between_evaluations(const Algorithm& algorithm, const Options& options, double n,
                              double d) {
  const std::string& name = algorithm.name;
  if (name == "cmaes") return {2 * n * d * d * d, "each sample is a D x D x D product"};
  if (name == "xnes") return {2 * n * d * d, "each generation sums N outer products"};
  if (name == "gaco") {
    const auto ker = static_cast<double>(options.integer("ker"));
    return {ker * ker * d / 2, "each generation compares every pair of the archive"};
  }
  if (name == "pso" || name == "pso_gen") {
    const std::int64_t type = options.integer("neighb_type");
    const auto param = static_cast<double>(options.integer("neighb_param"));
    if (type == 1 && options.integer("variant") == 6)
      return {n * n, "the fully informed swarm links every particle to all"};
    if (type == 2 || type == 4) return {n * param, "each particle's neighbours are scanned"};
  }
  return {n * d, "each generation handles the N x D population"};
}

// A budget of S seconds may be overrun by 10 % of S + 0.5 s; pagmo's work between two
// evaluations, at the 1e9 simple operations a second of a loaded core, must fit in it.
constexpr double kOperationsPerSecond = 1e9;

}  // namespace

OptionSet PagmoSolver::options(const Algorithm& algorithm) {
  OptionSet set;
  set.integer("population", algorithm.default_population, algorithm.min_population, 1e6,
              algorithm.default_population == 1
                  ? "population size N (the method improves the best individual)"
                  : "population size N")
      .optional_integer(algorithm.length_option(), 1, kMaxLength, length_doc(algorithm));
  algorithm.declare(set);
  return set.choice(
      "constraints", Constraints::penalty,
      {{"penalty", Constraints::penalty},
       {"native", Constraints::native},
       {"self_adaptive", Constraints::self_adaptive}},
      "penalty: minimise the problem's cost; native: pagmo's constrained problem (gaco, ihs); "
      "self_adaptive: pagmo's cstrs_self_adaptive around the algorithm, on the constrained "
      "problem");
}

PagmoSolver::PagmoSolver(const Algorithm& algorithm, const Options& options)
    : algorithm_(algorithm),
      options_(options),
      population_(options.integer("population")),
      length_(options.has(algorithm.length_option())
                  ? std::optional(options.integer(algorithm.length_option()))
                  : std::nullopt),
      constraints_(options.choice<Constraints>("constraints")) {
  if (constraints_ == Constraints::native && !algorithm.constrained)
    throw usage_error(name() +
                      ": constraints = native needs an algorithm that handles constraints "
                      "itself (pagmo:gaco, pagmo:ihs); use constraints = self_adaptive or penalty");
  check_related_options(algorithm, options, population_);
  try {  // pagmo's constructors check relations between parameters (Tf < Ts, stop_range, ...)
    make(static_cast<unsigned>(length_.value_or(static_cast<std::int64_t>(kMaxLength))), 0,
         nullptr);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw usage_error(name() + ": pagmo refused the options: " + pagmo_message(e));
  }
}

std::string PagmoSolver::extra_info() const {
  std::ostringstream out;
  out << "pagmo 2 " << algorithm_.name << ", N = " << population_ << ", "
      << algorithm_.length_option() << " = "
      << (length_ ? std::to_string(*length_) : std::string("sized to the budget"));
  // Only what differs from pagmo's defaults, as the OMPL planners do.
  const OptionSet declared = options(algorithm_);
  for (const OptionSpec& spec : declared.specs()) {
    if (spec.name == "population" || spec.name == algorithm_.length_option()) continue;
    const nlohmann::json& value = options_.json().at(spec.name);
    if (value != spec.default_value) out << ", " << spec.name << " = " << value.dump();
  }
  return out.str();
}

Requirements PagmoSolver::requirements() const {
  Requirements needs;
  needs.constraints = constraints_ != Constraints::penalty;
  return needs;
}

pg::algorithm PagmoSolver::make(unsigned length, unsigned seed, const pg::bfe* bfe) const {
  if (constraints_ != Constraints::self_adaptive)
    return algorithm_.make(options_, {length, seed, bfe});
  // pagmo's own usage: one generation of the inner algorithm per iteration of the wrapper.
  return pg::algorithm(
      pg::cstrs_self_adaptive(length, algorithm_.make(options_, {1, seed, bfe}), seed));
}

// Before pagmo builds the population: it must fit in memory, and an evaluation budget must pay
// for it, since pagmo evaluates the whole of it before anything else (and an evolve() after a
// spent budget would still do a generation's work before its first evaluation).
void PagmoSolver::check_population_fits(const Problem& problem, Context& context,
                                        bool constrained) const {
  const std::string sizes = "population = " + std::to_string(population_) +
                            " (D = " + std::to_string(problem.dimension()) + ")";
  require_memory(population_bytes(algorithm_, options_, population_, problem.dimension(),
                                  1 + (constrained ? problem.constraint_count() : 0)),
                 sizes);
  if (const auto seconds = context.budget().seconds) {
    const Work work =
        work_between_evaluations(algorithm_, options_, static_cast<double>(population_),
                                 static_cast<double>(problem.dimension()));
    const double absorbed = (0.1 * *seconds + 0.5) * kOperationsPerSecond;
    if (work.operations > absorbed) {
      std::ostringstream out;
      out.precision(2);
      out << sizes << ": " << name() << " would compute about " << work.operations
          << " operations per generation between two evaluations (" << work.why
          << "), which no budget can interrupt; a time budget of " << *seconds
          << " s absorbs at most " << absorbed
          << ": lower 'population' (or 'ker', 'neighb_param') or give more time";
      throw usage_error(out.str());
    }
  }
  if (context.budget().evaluations && population_ > context.evaluator().remaining())
    throw usage_error(sizes + " exceeds the " + std::to_string(context.evaluator().remaining()) +
                      " evaluations the budget leaves: pagmo evaluates the whole initial "
                      "population first; lower 'population' or raise the budget");
}

unsigned PagmoSolver::planned_length(const Problem& problem, Context& context) const {
  const std::int64_t left =
      context.budget().evaluations
          ? context.evaluator().remaining()
          : kPlannedEvaluations - static_cast<std::int64_t>(context.evaluator().evaluations());
  const std::int64_t per_unit =
      algorithm_.evaluations_per_unit(population_, problem.dimension(), options_);
  const double units = std::ceil(static_cast<double>(std::max<std::int64_t>(left, 1)) /
                                 static_cast<double>(per_unit));
  return static_cast<unsigned>(std::clamp(units, 1.0, kMaxLength));
}

Result PagmoSolver::solve(const Problem& problem, const std::vector<Vector>& start,
                          Context& context) {
  Link link(problem, context, constraints_ != Constraints::penalty);
  pg::problem udp{Udp(&link)};
  if (link.constrained()) udp.set_c_tol(problem.constraint_tolerance());
  const pg::bfe bfe{Bfe{}};
  // The upper 32 bits of each draw: pagmo's seeds are unsigned.
  const auto population_seed = static_cast<unsigned>(context.random().bits() >> 32);
  const auto algorithm_seed = static_cast<unsigned>(context.random().bits() >> 32);
  StopReason reason = StopReason::finished;
  check_population_fits(problem, context, link.constrained());
  try {
    pg::population population(udp, bfe, static_cast<pg::population::size_type>(population_),
                              population_seed);
    // An initial population that spent the budget leaves nothing to evolve; evolve() would
    // still run the work before its first evaluation (cmaes samples N points at D^3 each).
    if (!context.next_iteration_allowed()) return context.finish(reason);
    // A pipeline's start points take the places of the worst individuals, as in our swarms.
    for (std::size_t k = 0; k < std::min(start.size(), population.size()); ++k) {
      const Vector x = problem.bounds().clamp(start[k]);
      population.set_x(population.worst_idx(), pg::vector_double(x.data(), x.data() + x.size()));
    }
    const unsigned length =
        length_ ? static_cast<unsigned>(*length_) : planned_length(problem, context);
    const pg::algorithm algorithm = make(length, algorithm_seed, &bfe);
    link.start_rows(algorithm_.evaluations_per_row(population_, problem.dimension(), length),
                    population_);
    algorithm.evolve(population);
    link.close_rows();
    // pagmo's own stopping criteria (ftol, xtol, stop_range, ...) end a run before its length;
    // behind the self-adaptive wrapper's fitness cache the count says nothing, so it is left out.
    const auto planned =
        static_cast<std::int64_t>(length) *
        algorithm_.evaluations_per_unit(population_, problem.dimension(), options_);
    if (constraints_ != Constraints::self_adaptive && link.evaluations_since_rows() < planned)
      reason = StopReason::converged;
  } catch (const Interrupt&) {
    if (link.fault()) std::rethrow_exception(link.fault());
    link.close_rows();  // a budget or an observer; finish() names it
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw usage_error(name() + ": pagmo refused the run on problem '" + problem.name() +
                      "': " + pagmo_message(e));
  }
  return context.finish(reason);
}

}  // namespace columba::pagmo
