#include "planners.hpp"

#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>

#include <memory>

#include "metric_fmt.hpp"

namespace columba::ompl {

namespace {

namespace og = ::ompl::geometric;

constexpr double kBig = 1e6;

template <class P>
std::function<::ompl::base::PlannerPtr(const ::ompl::base::SpaceInformationPtr&)> allocator() {
  return [](const ::ompl::base::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

Parameter real(std::string name, double value, Range range, std::string doc) {
  return {std::move(name), OptionType::real, value, range, std::move(doc)};
}
Parameter integer(std::string name, double value, double min, double max, std::string doc) {
  return {std::move(name), OptionType::integer, value, Range{min, max}, std::move(doc)};
}
Parameter boolean(std::string name, bool value, std::string doc) {
  return {std::move(name), OptionType::boolean, value ? 1.0 : 0.0, Range{}, std::move(doc)};
}

// --- The parameters several planners share, in OMPL's words ---
Parameter range() {
  return real("range", 0.0, Range::at_least(0.0),
              "longest motion added to the tree; 0: OMPL's choice, a fifth of the workspace's "
              "largest extent");
}
Parameter goal_bias() {
  return real("goal_bias", 0.05, Range::closed(0.0, 1.0), "probability of sampling the goal");
}
Parameter rewire_factor(double value, double max) {
  return real(
      "rewire_factor", value, Range::closed(1.0, max),
      "scale of the rewiring radius (or number of neighbours) over its theoretical minimum");
}
Parameter use_k_nearest(bool value = true) {
  return boolean("use_k_nearest", value, "rewire with the k nearest neighbours, not a radius");
}
Parameter delay_collision_checking() {
  return boolean("delay_collision_checking", true,
                 "test a candidate parent's motion only once its cost would improve the state");
}
Parameter number_sampling_attempts() {
  return integer("number_sampling_attempts", 100, 1, kBig,
                 "attempts to draw an informed (or rejection) sample before giving up");
}
Parameter prune_threshold(const char* name) {
  return real(name, 0.05, Range::closed(0.0, 1.0),
              "prune the tree when the best cost improves by at least this fraction");
}
// OMPL draws a whole batch (up to twice its size in attempts) before it next asks the
// termination condition, so the batch's size bounds how far a run can overrun its time budget:
// 100 000 attempts take a few tenths of a second.
constexpr double kMaxBatch = 1e5;

Parameter samples_per_batch() {
  return integer("samples_per_batch", 100, 1, kMaxBatch,
                 "samples added to the graph per batch (at most 100 000: a batch is drawn whole "
                 "before the planner next looks at the clock)");
}
Parameter use_graph_pruning() {
  return boolean("use_graph_pruning", true,
                 "prune states that cannot improve the current solution");
}
Parameter find_approximate_solutions(bool value) {
  return boolean("find_approximate_solutions", value,
                 "track the state closest to the goal as an approximate solution");
}

// InformedRRTstar's parameters; SORRTstar has the same with ordered sampling on.
std::vector<Parameter> informed_rrt_star_family(bool ordered) {
  return {range(),
          goal_bias(),
          rewire_factor(1.1, 2.0),
          use_k_nearest(),
          delay_collision_checking(),
          number_sampling_attempts(),
          boolean("ordered_sampling", ordered, "draw samples in batches, cheapest first"),
          integer("ordering_batch_size", ordered ? 100 : 1, 1, kBig,
                  "samples per batch of ordered_sampling"),
          prune_threshold("prune_threshold")};
}

// RRTstar's: InformedRRTstar's and the switches of its own informed variants. focus_search comes
// first: it sets four of the others, which may then be set apart.
std::vector<Parameter> rrt_star_parameters() {
  std::vector<Parameter> all = {
      boolean("focus_search", false,
              "shorthand for informed sampling, tree pruning, pruned measure and new-state "
              "rejection")};
  for (Parameter& p : informed_rrt_star_family(false)) all.push_back(std::move(p));
  all.push_back(boolean("tree_pruning", false, "prune the tree by the current solution's cost"));
  all.push_back(
      boolean("pruned_measure", false, "measure the pruned space to scale the rewiring radius"));
  all.push_back(boolean("informed_sampling", false, "sample the informed set directly"));
  all.push_back(boolean("sample_rejection", false, "reject samples outside the informed set"));
  all.push_back(boolean("new_state_rejection", false,
                        "reject new states that cannot improve the current solution"));
  all.push_back(boolean("use_admissible_heuristic", true,
                        "use the admissible cost-to-come heuristic when rejecting and pruning"));
  return all;
}

std::vector<Parameter> bit_star_family() {
  return {rewire_factor(1.1, 3.0),
          samples_per_batch(),
          use_k_nearest(),
          use_graph_pruning(),
          prune_threshold("prune_threshold_as_fractional_cost_change"),
          boolean("use_just_in_time_sampling", false,
                  "draw samples only where the search needs them (for unbounded spaces)"),
          boolean("drop_unconnected_samples_on_prune", false,
                  "drop the samples not yet connected to the tree when pruning"),
          boolean("stop_on_each_solution_improvement", false,
                  "return after each improvement of the solution (for anytime use)"),
          find_approximate_solutions(false)};
}

std::vector<Parameter> abit_star_parameters() {
  std::vector<Parameter> all = bit_star_family();
  all.push_back(real("initial_inflation_factor", 1e6, Range::at_least(1.0),
                     "inflation of the heuristic for the first search of each batch"));
  all.push_back(real("inflation_scaling_parameter", 10.0, Range::at_least(1.0),
                     "how fast the inflation falls with the number of samples"));
  all.push_back(real("truncation_scaling_parameter", 5.0, Range::at_least(1.0),
                     "how fast the search truncation falls with the number of samples"));
  return all;
}

std::vector<Parameter> fmt_parameters() {
  return {integer("num_samples", 1000, 1, kBig, "samples drawn before the march starts"),
          real("radius_multiplier", 1.1, Range::above(0.0),
               "scale of the neighbourhood radius over its theoretical minimum"),
          use_k_nearest(),
          boolean("cache_cc", true, "cache the collision checks of motions"),
          boolean("heuristics", false, "order the march by cost-to-come plus cost-to-go"),
          boolean("extended_fmt", true, "add samples and continue when the march fails")};
}

}  // namespace

const std::vector<Planner>& planners() {
  static const std::vector<Planner> table = {
      {"RRTstar", "Karaman and Frazzoli's RRT*: an RRT that rewires towards the lower cost",
       "classompl_1_1geometric_1_1RRTstar.html", allocator<og::RRTstar>(), rrt_star_parameters()},
      {"InformedRRTstar", "Gammell et al.'s Informed RRT*: RRT* sampling the informed set",
       "classompl_1_1geometric_1_1InformedRRTstar.html", allocator<og::InformedRRTstar>(),
       informed_rrt_star_family(false)},
      {"SORRTstar", "Gammell et al.'s Sorted RRT*: Informed RRT* taking its samples cheapest first",
       "classompl_1_1geometric_1_1SORRTstar.html", allocator<og::SORRTstar>(),
       informed_rrt_star_family(true)},
      {"RRTsharp",
       "Arslan and Tsiotras' RRT#: RRT* with a replanning step over the whole tree",
       "classompl_1_1geometric_1_1RRTsharp.html",
       allocator<og::RRTsharp>(),
       {range(), goal_bias(), rewire_factor(1.1, 2.0), use_k_nearest(), number_sampling_attempts(),
        boolean("informed_sampling", false, "sample the informed set directly"),
        boolean("sample_rejection", false, "reject samples outside the informed set"),
        integer("rejection_variant", 0, 0, 3, "which samples to reject (0: none, 1-3: variants)"),
        real("rejection_variant_alpha", 1.0, Range::closed(0.0, 1.0),
             "alpha of rejection variants 2, 3"),
        boolean("update_children", true, "propagate a cost change to every descendant")}},
      {"LBTRRT",
       "Salzman and Halperin's lower-bound tree RRT: near-optimal in path length",
       "classompl_1_1geometric_1_1LBTRRT.html",
       allocator<og::LBTRRT>(),
       {range(), goal_bias(),
        real("epsilon", 0.4, Range::at_least(0.0),
             "approximation factor: the path is within 1 + epsilon of the shortest")}},
      {"BITstar", "Gammell et al.'s Batch Informed Trees: ordered search of batches of samples",
       "classompl_1_1geometric_1_1BITstar.html", allocator<og::BITstar>(), bit_star_family()},
      {"ABITstar", "Strub and Gammell's Advanced BIT*: BIT* with an inflated, truncated search",
       "classompl_1_1geometric_1_1ABITstar.html", allocator<og::ABITstar>(),
       abit_star_parameters()},
      {"AITstar",
       "Strub and Gammell's Adaptively Informed Trees: BIT* with a learnt heuristic",
       "classompl_1_1geometric_1_1AITstar.html",
       allocator<og::AITstar>(),
       {rewire_factor(1.0, 3.0), samples_per_batch(), use_k_nearest(), use_graph_pruning(),
        find_approximate_solutions(true)}},
      {"PRMstar",
       "Karaman and Frazzoli's PRM*: a roadmap connecting each state to ~log n others",
       "classompl_1_1geometric_1_1PRMstar.html",
       allocator<og::PRMstar>(),
       {}},
      {"LazyPRMstar",
       "Bohlin and Kavraki's Lazy PRM, PRM* style: motions checked once on a path",
       "classompl_1_1geometric_1_1LazyPRMstar.html",
       allocator<og::LazyPRMstar>(),
       {}},
      {"FMT",
       "Janson et al.'s Fast Marching Tree: a lazy dynamic programme over a batch of samples",
       "classompl_1_1geometric_1_1FMT.html", allocator<MetricFmt>(), fmt_parameters()},
  };
  return table;
}

}  // namespace columba::ompl
