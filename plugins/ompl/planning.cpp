#include "planning.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <limits>
#include <memory>

#include "columba/error.hpp"

namespace columba::ompl {

namespace {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;

Eigen::Map<const Eigen::VectorXd> point(const ob::State* state, int dimension) {
  return {state->as<ob::RealVectorStateSpace::StateType>()->values, dimension};
}

class FormValidity final : public ob::StateValidityChecker {
 public:
  FormValidity(const ob::SpaceInformationPtr& si, const PathForm& form, Meter& meter)
      : ob::StateValidityChecker(si),
        form_(form),
        meter_(meter),
        dimension_(static_cast<int>(form.start().size())),
        start_(form.start()),
        goal_(form.goal()) {
    specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::APPROXIMATE;
  }

  bool isValid(const ob::State* state) const override {
    double clearance = 0;
    return isValid(state, clearance);
  }
  bool isValid(const ob::State* state, double& dist) const override {
    const auto p = point(state, dimension_);
    // Once the budget is spent every other state is refused unseen: a planner that draws a
    // whole batch of samples before it next asks its termination condition (BIT*'s
    // samples_per_batch) then files none of them, and returns within the budget.
    if (meter_.stop()) {
      dist = 0;
      return p == start_ || p == goal_;
    }
    meter_.charge();
    bool valid = false;
    {
      const Evaluator::CostClock clock(meter_.evaluator());
      valid = form_.valid(p, &dist);
    }
    return valid || p == start_ || p == goal_;
  }
  double clearance(const ob::State* state) const override {
    double dist = 0;
    isValid(state, dist);
    return dist;
  }

 private:
  const PathForm& form_;
  Meter& meter_;
  int dimension_;
  Vector start_, goal_;
};

class SegmentObjective final : public ob::OptimizationObjective {
 public:
  SegmentObjective(const ob::SpaceInformationPtr& si, const PathForm& form, Meter& meter)
      : ob::OptimizationObjective(si),
        form_(form),
        meter_(meter),
        dimension_(static_cast<int>(form.start().size())) {
    description_ = "the problem's decomposed cost";
  }

  ob::Cost stateCost(const ob::State* state) const override {
    meter_.charge();
    const Evaluator::CostClock clock(meter_.evaluator());
    return ob::Cost(form_.vertex_cost(point(state, dimension_)));
  }
  ob::Cost initialCost(const ob::State* state) const override { return stateCost(state); }
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    meter_.charge();
    const auto pa = point(a, dimension_), pb = point(b, dimension_);
    const Evaluator::CostClock clock(meter_.evaluator());
    return ob::Cost(form_.segment_cost(pa, pb) + form_.vertex_cost(pb));
  }
  bool isSymmetric() const override { return false; }

 private:
  const PathForm& form_;
  Meter& meter_;
  int dimension_;
};

ob::ScopedState<ob::RealVectorStateSpace> state(const ob::StateSpacePtr& space, const Vector& p) {
  ob::ScopedState<ob::RealVectorStateSpace> s(space);
  for (Eigen::Index i = 0; i < p.size(); ++i) s[static_cast<unsigned>(i)] = p[i];
  return s;
}

ob::SpaceInformationPtr space_information(const PathForm& form, const PlanSettings& settings,
                                          Meter& meter) {
  const Bounds& box = form.workspace();
  const auto dimension = static_cast<unsigned>(box.dimension());
  auto space = std::make_shared<ob::RealVectorStateSpace>(dimension);
  ob::RealVectorBounds bounds(dimension);
  for (unsigned i = 0; i < dimension; ++i) {
    bounds.setLow(i, box.lower[i]);
    bounds.setHigh(i, box.upper[i]);
  }
  space->setBounds(bounds);
  space->setLongestValidSegmentFraction(settings.longest_valid_segment_fraction);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<FormValidity>(si, form, meter));
  si->setup();
  return si;
}

ob::OptimizationObjectivePtr objective(const ob::SpaceInformationPtr& si, const PathForm& form,
                                       const PlanSettings& settings, Meter& meter) {
  ob::OptimizationObjectivePtr made;
  if (settings.objective == Objective::segments)
    made = std::make_shared<SegmentObjective>(si, form, meter);
  else
    made = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  made->setCostThreshold(ob::Cost(-std::numeric_limits<double>::infinity()));
  return made;
}

PlannedPath solution(const ob::ProblemDefinition& pdef, const PathForm& form) {
  PlannedPath planned;
  if (!pdef.hasSolution()) return planned;
  const auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef.getSolutionPath());
  if (!path || path->getStateCount() == 0) return planned;
  planned.kind =
      pdef.hasExactSolution() ? PlannedPath::Kind::exact : PlannedPath::Kind::approximate;
  const int dimension = static_cast<int>(form.start().size());
  for (const ob::State* s : path->getStates()) planned.vertices.emplace_back(point(s, dimension));
  // Start and goal exactly: an approximate path stops short of the goal, and a goal region's
  // threshold lets an exact one stop within it.
  if (planned.vertices.front() != form.start())
    planned.vertices.insert(planned.vertices.begin(), form.start());
  if (planned.vertices.back() != form.goal()) planned.vertices.push_back(form.goal());
  return planned;
}

// Clears the planner when it goes, returned from or thrown out of solve(): OMPL 1.5's LazyPRM (so
// LazyPRMstar) frees its roadmap's states in clear() but not in its destructor (OMPL issue 833,
// fixed in 1.6), which leaked the whole roadmap of every run. The solution path in the problem
// definition holds copies of its states, so it outlives this.
class ClearedAtExit {
 public:
  explicit ClearedAtExit(ob::Planner& planner) : planner_(planner) {}
  ~ClearedAtExit() { planner_.clear(); }
  ClearedAtExit(const ClearedAtExit&) = delete;
  ClearedAtExit& operator=(const ClearedAtExit&) = delete;

 private:
  ob::Planner& planner_;
};

}  // namespace

PlannedPath plan(const PathForm& form, const Planner& planner, const PlanSettings& settings,
                 Meter& meter) {
  const ob::SpaceInformationPtr si = space_information(form, settings, meter);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  const ob::StateSpacePtr& space = si->getStateSpace();
  pdef->setStartAndGoalStates(state(space, form.start()), state(space, form.goal()));
  pdef->setOptimizationObjective(objective(si, form, settings, meter));

  const ob::PlannerPtr ompl_planner = planner.allocate(si);
  const ClearedAtExit cleared(*ompl_planner);
  for (const auto& [name, value] : settings.parameters)
    if (!ompl_planner->params().setParam(name, value))
      throw Error("ompl:" + planner.name + ": OMPL refused " + name + " = " + value);
  ompl_planner->setProblemDefinition(pdef);
  ompl_planner->setup();
  ompl_planner->solve(ob::PlannerTerminationCondition([&meter] { return meter.stop(); }));
  return solution(*pdef, form);
}

}  // namespace columba::ompl
