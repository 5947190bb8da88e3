#include "ompl_solver.hpp"

#include <charconv>
#include <sstream>

#include "columba/context.hpp"
#include "columba/error.hpp"
#include "columba/memory.hpp"
#include "columba/path.hpp"
#include "meter.hpp"
#include "resample.hpp"
#include "session.hpp"

namespace columba::ompl {

namespace {

// The shortest text that reads back as the same double, as OMPL's setParam() parses it.
std::string exact_text(double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return std::string(buffer, end);
}

std::string value_text(const Parameter& parameter, const Options& options) {
  switch (parameter.type) {
    case OptionType::integer:
      return std::to_string(options.integer(parameter.name));
    case OptionType::boolean:
      return options.boolean(parameter.name) ? "1" : "0";
    default:
      return exact_text(options.real(parameter.name));
  }
}

double value_of(const Parameter& parameter, const Options& options) {
  switch (parameter.type) {
    case OptionType::integer:
      return static_cast<double>(options.integer(parameter.name));
    case OptionType::boolean:
      return options.boolean(parameter.name) ? 1.0 : 0.0;
    default:
      return options.real(parameter.name);
  }
}

// A batch planner's memory per sample: its state, its vertex (BIT*'s holds the edge queues'
// bookkeeping, FMT's the neighbour cache) and its place in the nearest-neighbour structure:
// BIT* on uav_path grows by some 350 bytes a sample, rounded up here for the edges to come.
constexpr double kBytesPerSample = 1024;

std::vector<Vector> straight_line(const PathForm& form) { return {form.start(), form.goal()}; }

const char* phase_of(PlannedPath::Kind kind) {
  switch (kind) {
    case PlannedPath::Kind::exact:
      return "exact solution";
    case PlannedPath::Kind::approximate:
      return "no exact solution: the approximate path";
    default:
      return "no solution: the straight line";
  }
}

}  // namespace

OptionSet OmplSolver::options(const Planner& planner) {
  OptionSet set;
  for (const Parameter& p : planner.parameters) {
    switch (p.type) {
      case OptionType::integer:
        set.integer(p.name, static_cast<std::int64_t>(p.default_value), p.range.min, p.range.max,
                    p.doc);
        break;
      case OptionType::boolean:
        set.boolean(p.name, p.default_value != 0, p.doc);
        break;
      default:
        set.real(p.name, p.default_value, p.range, p.doc);
    }
  }
  return set
      .choice("objective", "auto", {"auto", "segments", "length"},
              "what the planner minimises: the problem's decomposed cost (segments), the path "
              "length, or auto: segments when the problem's cost decomposes, else length")
      .real("longest_valid_segment_fraction", 0.01, Range::left_open(0.0, 1.0),
            "motion validation resolution: states are tested every this fraction of the "
            "workspace's largest extent along each motion (OMPL's StateSpace setting)")
      .real("default_seconds", 1.0, Range::left_open(0.0, 1e9),
            "planning time when the run has neither a time nor an evaluation budget (at most "
            "1e9 s, some 30 years)");
}

OmplSolver::OmplSolver(const Planner& planner, const Options& options)
    : planner_(planner),
      objective_(options.text("objective")),
      default_seconds_(options.real("default_seconds")) {
  settings_.longest_valid_segment_fraction = options.real("longest_valid_segment_fraction");
  std::ostringstream summary;
  // Only what differs from OMPL's defaults is set: some setters set others (RRT*'s
  // focus_search), and a default left alone is OMPL's own however the setters interact.
  for (const Parameter& p : planner.parameters) {
    if (p.name == "samples_per_batch" || p.name == "num_samples") {
      batch_option_ = p.name;
      batch_samples_ = options.integer(p.name);
    }
    if (value_of(p, options) == p.default_value) continue;
    settings_.parameters.emplace_back(p.name, value_text(p, options));
    summary << ", " << p.name << " = " << settings_.parameters.back().second;
  }
  summary_ = summary.str();
}

std::string OmplSolver::extra_info() const {
  std::ostringstream out;
  out << "OMPL " << planner_.name << ", objective " << objective_ << ", motion resolution "
      << settings_.longest_valid_segment_fraction << summary_;
  return out.str();
}

Requirements OmplSolver::requirements() const {
  Requirements needs;
  needs.path = true;
  needs.path_decomposition = objective_ == "segments";
  return needs;
}

Result OmplSolver::solve(const Problem& problem, const std::vector<Vector>& start,
                         Context& context) {
  const PathForm& form = *problem.path_form();
  const auto dimension = form.start().size();
  if (dimension != 2 && dimension != 3)
    throw usage_error(name() + " plans in 2-D or 3-D workspaces; problem '" + problem.name() +
                      "' has " + std::to_string(dimension) + " coordinates");
  if (!batch_option_.empty())
    require_memory(kBytesPerSample * static_cast<double>(batch_samples_),
                   batch_option_ + " = " + std::to_string(batch_samples_));
  Evaluator& evaluator = context.evaluator();
  for (const Vector& point : start) evaluator.evaluate(point);  // a given start competes too
  if (!context.next_iteration_allowed()) return context.finish(StopReason::finished);

  PlanSettings settings = settings_;
  settings.objective = objective_ == "length" || (objective_ == "auto" && !form.decomposes())
                           ? Objective::length
                           : Objective::segments;
  Meter meter(evaluator, context.budget(), form.waypoint_count() + 1, default_seconds_);
  PlannedPath planned;
  {
    const Session session(context.random().bits());
    planned = plan(form, planner_, settings, meter);
  }
  const bool solved = planned.kind != PlannedPath::Kind::none;
  const std::vector<Vector> waypoints =
      resample(solved ? planned.vertices : straight_line(form), form.waypoint_count());
  // Interpolation keeps the waypoints in the workspace; the clamp only guards the decision
  // bounds against rounding, since points outside them never become the run's best.
  evaluator.evaluate(problem.bounds().clamp(form.waypoints_to_decision(waypoints)));
  context.end_iteration(static_cast<std::int64_t>(planned.vertices.size()), phase_of(planned.kind));
  return context.finish(planned.kind == PlannedPath::Kind::exact ? StopReason::finished
                                                                 : StopReason::failure);
}

}  // namespace columba::ompl
