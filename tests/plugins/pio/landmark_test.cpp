// The shared phases on their own: survivor choice, the landmark move, the initial swarm.

#include "landmark.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "columba/context.hpp"
#include "columba/evaluator.hpp"
#include "swarm.hpp"

namespace columba::pio {
namespace {

class Sphere final : public Problem {
 public:
  explicit Sphere(Eigen::Index dimension)
      : bounds_{Vector::Constant(dimension, -5.0), Vector::Constant(dimension, 5.0)} {}
  std::string name() const override { return "sphere"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override { return x.squaredNorm(); }

 private:
  Bounds bounds_;
};

// A swarm of five pigeons in 2-D with known costs; pigeon 3 is the best, then 1, 4, 0, 2.
Swarm five_pigeons() {
  Swarm swarm;
  swarm.x.resize(2, 5);
  swarm.x << 0.0, 1.0, 2.0, 3.0, 4.0,  //
      4.0, 3.0, 2.0, 1.0, 0.0;
  swarm.cost = Vector::Map(std::vector<double>{4.0, 2.0, 5.0, 1.0, 3.0}.data(), 5);
  swarm.violation = Vector::Zero(5);
  swarm.best_x = swarm.x;
  swarm.best_cost = swarm.cost;
  swarm.best_violation = swarm.violation;
  swarm.global_x = swarm.x.col(3);
  swarm.global_cost = 1.0;
  return swarm;
}

Settings adaptive_landmark() {
  Settings settings;
  settings.landmark = LandmarkRule::adaptive;
  settings.population = 5;
  settings.w = 0.8;
  settings.n_dec = 2;
  return settings;
}

TEST(PioLandmark, KeepBestKeepsTheLowestCostsInOrder) {
  Swarm swarm = five_pigeons();
  keep_best(swarm, 3);
  ASSERT_EQ(swarm.size(), 3);
  EXPECT_EQ(swarm.cost, Vector::Map(std::vector<double>{1.0, 2.0, 3.0}.data(), 3));
  EXPECT_EQ(swarm.x.col(0), five_pigeons().x.col(3));
  EXPECT_EQ(swarm.best_x.col(1), five_pigeons().x.col(1));
  EXPECT_EQ(swarm.global_cost, 1.0);
}

TEST(PioLandmark, RankingKeepsIndexOrderOnTies) {
  Swarm swarm;
  swarm.cost = Vector::Map(std::vector<double>{2.0, 1.0, 2.0, 1.0}.data(), 4);
  swarm.violation = Vector::Zero(4);
  EXPECT_EQ(ranking(swarm), (std::vector<Eigen::Index>{1, 3, 0, 2}));
}

TEST(PioLandmark, FeasibilityRulesRankFeasiblePointsFirst) {
  Swarm swarm;
  swarm.cost = Vector::Map(std::vector<double>{2.0, 1.0, 3.0, 0.5}.data(), 4);
  swarm.violation = Vector::Map(std::vector<double>{0.0, 0.4, 0.0, 0.2}.data(), 4);
  OptionSet declared;
  declare_constraint_handling(declared);
  swarm.rule = FeasibilityRule(declared.resolve({{"constraint_handling", "feasibility"}}, "test"));
  // Feasible 0 (f = 2) and 2 (f = 3) first, then by violation: 3 (0.2), 1 (0.4).
  EXPECT_EQ(ranking(swarm), (std::vector<Eigen::Index>{0, 2, 3, 1}));
  // Deb's fitness: f where feasible, the worst feasible f (3) plus the violation elsewhere.
  const Vector fitness = swarm.rule.fitness(swarm.cost, swarm.violation);
  EXPECT_DOUBLE_EQ(fitness[1], 3.4);
  EXPECT_DOUBLE_EQ(fitness[3], 3.2);
  EXPECT_DOUBLE_EQ(fitness[0], 2.0);
}

TEST(PioLandmark, PopulationAndCompressionFollowTheSwitches) {
  Settings settings = adaptive_landmark();
  EXPECT_EQ(landmark_population(settings, 5), 4);
  settings.schedule = PopulationSchedule::paper;  // ceil(0.8·5 − 2) = 2
  EXPECT_EQ(landmark_population(settings, 4), 2);
  settings.landmark = LandmarkRule::halving;
  EXPECT_EQ(landmark_population(settings, 5), 3);
  EXPECT_EQ(landmark_compression(settings, 170), 1.0);
  settings.landmark = LandmarkRule::adaptive;
  EXPECT_NEAR(landmark_compression(settings, 200), 0.0, 1e-15);
  settings.clock = CompressionClock::global;
  EXPECT_NEAR(landmark_compression(settings, 151), 0.1409369, 1e-7);
}

TEST(PioLandmark, SurvivorsMoveTowardsTheCentreAndTheBestIsKept) {
  Swarm swarm = five_pigeons();
  const Settings settings = adaptive_landmark();
  Swarm survivors = five_pigeons();
  keep_best(survivors, 4);
  const Vector center = landmark_center(survivors.x, survivors.cost, settings.center);
  Random random(11);
  landmark_move(swarm, settings, 151, random);
  ASSERT_EQ(swarm.size(), 4);
  EXPECT_EQ(swarm.cost[0], 1.0);  // the best pigeon survives, first
  EXPECT_EQ(swarm.global_cost, 1.0);
  for (Eigen::Index i = 0; i < 4; ++i) {
    for (Eigen::Index d = 0; d < 2; ++d) {
      const double before = survivors.x(d, i);
      const double after = swarm.x(d, i);
      // X + U·ω·(Xc − X) with U·ω in [0, 1): between the old position and the centre.
      EXPECT_GE((after - before) * (center[d] - before), 0.0) << i << "," << d;
      EXPECT_LE(std::abs(after - before), std::abs(center[d] - before)) << i << "," << d;
    }
  }
  EXPECT_NE(swarm.x, survivors.x);
}

TEST(PioLandmark, ZeroCompressionHoldsTheSurvivorsStill) {
  Swarm swarm = five_pigeons();
  Random random(3);
  landmark_move(swarm, adaptive_landmark(), 200, random);  // ω(t = Nc2) = 2s − 1 = 0
  Swarm survivors = five_pigeons();
  keep_best(survivors, 4);
  EXPECT_TRUE(swarm.x.isApprox(survivors.x, 1e-15));
}

struct Bench {
  Sphere problem{3};
  Evaluator evaluator{problem, Budget{}, nullptr};
  Random random{5};
  Context context{evaluator, random, Budget{}};
};

TEST(PioSwarm, ChaoticPoolEvaluatesAllAndKeepsTheBest) {
  Settings settings;
  settings.population = 4;
  settings.init = Init::chaotic;
  settings.chaotic_pool = 3;
  Bench run;
  const Swarm swarm = initial_swarm(settings, {}, run.context);
  EXPECT_EQ(run.evaluator.evaluations(), 12);
  ASSERT_EQ(swarm.size(), 4);
  EXPECT_TRUE(std::is_sorted(swarm.cost.begin(), swarm.cost.end()));
  EXPECT_EQ(swarm.global_cost, swarm.cost[0]);
  EXPECT_EQ(run.evaluator.best_cost(), swarm.cost[0]);  // the best of all 12
}

TEST(PioSwarm, StartReplacesTheWorstMember) {
  Settings settings;
  settings.population = 6;
  Bench plain;
  const Swarm without = initial_swarm(settings, {}, plain.context);
  Bench seeded;
  const Swarm with = initial_swarm(settings, {Vector::Constant(3, 9.0)}, seeded.context);
  EXPECT_EQ(seeded.evaluator.evaluations(), 7);
  Eigen::Index worst = 0;
  without.cost.maxCoeff(&worst);
  // The start is clipped to the bounds: (5, 5, 5), cost 75.
  EXPECT_EQ(with.x.col(worst), Vector::Constant(3, 5.0));
  EXPECT_EQ(with.cost[worst], 75.0);
  for (Eigen::Index i = 0; i < 6; ++i) {
    if (i != worst) {
      EXPECT_EQ(with.x.col(i), without.x.col(i));
    }
  }
}

TEST(PioSwarm, EvaluateUpdatesBestsGreedily) {
  Swarm swarm = five_pigeons();
  Sphere plane(2);
  Evaluator evaluator(plane, Budget{}, nullptr);
  Random random(1);
  Context context(evaluator, random, Budget{});
  swarm.x.col(0) = Vector::Zero(2);           // cost 0 < 4: new personal and global best
  swarm.x.col(1) = Vector::Constant(2, 3.0);  // cost 18 > 2: personal best stays
  evaluate(swarm, context);
  EXPECT_EQ(swarm.best_cost[0], 0.0);
  EXPECT_EQ(swarm.best_x.col(0), Vector::Zero(2));
  EXPECT_EQ(swarm.best_cost[1], 2.0);
  EXPECT_EQ(swarm.global_cost, 0.0);
  EXPECT_EQ(swarm.global_x, Vector::Zero(2));
}

}  // namespace
}  // namespace columba::pio
