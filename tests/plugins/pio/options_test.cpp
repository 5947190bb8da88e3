// The three components as `columba plugins` shows them, and the option combinations they refuse.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "columba/error.hpp"
#include "test_support.hpp"

namespace columba {
namespace {

const Registry& registry() { return test::bundled_registry(); }

std::vector<std::string> option_names(const std::string& solver) {
  std::vector<std::string> names;
  for (const OptionSpec& spec : registry().find(ComponentKind::solver, solver).options.specs())
    names.push_back(spec.name);
  return names;
}

// The message of the usage error that making `solver` with `options` throws.
std::string refusal(const std::string& solver, const nlohmann::json& options) {
  try {
    registry().make_solver(solver, options);
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage()) << e.what();
    return e.what();
  }
  ADD_FAILURE() << solver << " accepted " << options.dump();
  return {};
}

TEST(PioOptions, TheLibraryExportsThreeSolvers) {
  const auto solvers = registry().names(ComponentKind::solver);
  for (const char* name : {"pio", "qpio", "aoqpio"}) {
    EXPECT_NE(std::find(solvers.begin(), solvers.end(), name), solvers.end()) << name;
    const ComponentInfo& info = registry().find(ComponentKind::solver, name);
    EXPECT_EQ(info.file.filename(), "columba_pio.so");
    EXPECT_NE(info.summary.find("replaces the worst member"), std::string::npos) << name;
  }
}

TEST(PioOptions, EachSolverDeclaresItsOwnOptions) {
  using Names = std::vector<std::string>;
  EXPECT_EQ(option_names("pio"), (Names{"population", "Nc1", "Nc2", "R", "landmark_center",
                                        "constraint_handling", "epsilon_cp", "epsilon_tc"}));
  EXPECT_EQ(option_names("qpio"),
            (Names{"population", "Nc1", "Nc2", "R", "landmark_center", "constraint_handling",
                   "epsilon_cp", "epsilon_tc", "q", "sign_draw"}));
  EXPECT_EQ(option_names("aoqpio"), (Names{"population",
                                           "Nc1",
                                           "Nc2",
                                           "R",
                                           "landmark_center",
                                           "constraint_handling",
                                           "epsilon_cp",
                                           "epsilon_tc",
                                           "q",
                                           "sign_draw",
                                           "init",
                                           "chaotic_pool",
                                           "mu",
                                           "adaptive_r",
                                           "a",
                                           "b",
                                           "landmark",
                                           "population_schedule",
                                           "compression_clock",
                                           "w",
                                           "s",
                                           "N_dec"}));
}

TEST(PioOptions, DefaultsAreTable1AndTheSpec) {
  const nlohmann::json values =
      registry().resolve_options(ComponentKind::solver, "aoqpio", nullptr).json();
  const nlohmann::json expected = {{"population", 150},
                                   {"Nc1", 150},
                                   {"Nc2", 200},
                                   {"R", 0.2},
                                   {"landmark_center", "weighted_mean"},
                                   {"q", 0.5},
                                   {"sign_draw", "independent"},
                                   {"init", "chaotic"},
                                   {"chaotic_pool", 1},
                                   {"mu", 4.0},
                                   {"adaptive_r", true},
                                   {"a", 1.0},
                                   {"b", 100.0},
                                   {"landmark", "adaptive"},
                                   {"population_schedule", "geometric"},
                                   {"compression_clock", "phase"},
                                   {"w", 0.8},
                                   {"s", 0.5},
                                   {"N_dec", 10},
                                   {"constraint_handling", "penalty"},
                                   {"epsilon_cp", 5.0},
                                   {"epsilon_tc", 0.2}};
  EXPECT_EQ(values, expected);
}

TEST(PioOptions, ExtraInfoSummarisesTheSettings) {
  EXPECT_EQ(registry().make_solver("pio")->extra_info(),
            "N = 150, Nc1 = 150, Nc2 = 200, R = 0.2, landmark_center = weighted_mean");
  const std::string info = registry().make_solver("aoqpio")->extra_info();
  EXPECT_NE(info.find("R = adaptive (a = 1, b = 100)"), std::string::npos) << info;
  EXPECT_NE(info.find("init = chaotic"), std::string::npos) << info;
  EXPECT_NE(info.find("landmark = adaptive (geometric schedule"), std::string::npos) << info;
}

TEST(PioOptions, LandmarkMustFollowMapCompass) {
  for (const char* solver : {"pio", "qpio", "aoqpio"}) {
    const std::string message = refusal(solver, {{"Nc1", 150}, {"Nc2", 150}});
    EXPECT_NE(message.find(std::string("solver '") + solver + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("Nc2 (150) must be greater than Nc1 (150)"), std::string::npos)
        << message;
  }
}

TEST(PioOptions, NdecMustNotExceedThePopulation) {
  const std::string message = refusal("aoqpio", {{"population", 8}, {"N_dec", 10}});
  EXPECT_NE(message.find("N_dec (10) must not exceed the population N (8)"), std::string::npos)
      << message;
  // With the halving landmark N_dec plays no part, so it is not held against the population.
  EXPECT_NO_THROW(registry().make_solver(
      "aoqpio", {{"population", 8}, {"N_dec", 10}, {"landmark", "halving"}}));
}

TEST(PioOptions, LiteralScheduleMustKeepAPigeon) {
  const std::string message =
      refusal("aoqpio", {{"population_schedule", "paper"}, {"w", 0.05}, {"N_dec", 10}});
  EXPECT_NE(message.find("w*N - N_dec"), std::string::npos) << message;
}

TEST(PioOptions, OutOfRangeValuesNameTheKey) {
  for (double s : {0.0, 1.0, 1.5}) {
    const std::string message = refusal("aoqpio", {{"s", s}});
    EXPECT_NE(message.find("'s'"), std::string::npos) << message;
  }
  EXPECT_NE(refusal("qpio", {{"q", 1.5}}).find("'q'"), std::string::npos);
  EXPECT_NE(refusal("aoqpio", {{"mu", 4.5}}).find("'mu'"), std::string::npos);
  EXPECT_NE(refusal("aoqpio", {{"landmark", "thirds"}}).find("halving"), std::string::npos);
  // pio has no quantum or adaptive options.
  EXPECT_NE(refusal("pio", {{"init", "chaotic"}}).find("init"), std::string::npos);
}

}  // namespace
}  // namespace columba
