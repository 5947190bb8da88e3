// The report keys of a path (docs/plugins.md, "Report keys") as `--path-out` and the figures read
// them: a report that breaks the contract is a usage error naming the vertex, never a JSON crash.

#include "path_output.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "columba/error.hpp"

namespace columba::cli {
namespace {

std::string message_of(const nlohmann::json& report) {
  try {
    path_from_report(report, "flat");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(PathOutput, VerticesFromStartWaypointsGoalOrPath) {
  const nlohmann::json split = {
      {"start", {0, 0, 1}}, {"waypoints", {{1, 2, 3}}}, {"goal", {4, 5, 6}}};
  EXPECT_EQ(path_from_report(split, "p"), nlohmann::json({{0, 0, 1}, {1, 2, 3}, {4, 5, 6}}));
  const nlohmann::json whole = {{"path", {{0, 0, 1}, {4, 5, 6}}}};
  EXPECT_EQ(path_from_report(whole, "p"), whole["path"]);
}

TEST(PathOutput, TwoDimensionalPointsAreAUsageErrorNamingTheVertex) {
  const nlohmann::json flat = {{"start", {0, 0}}, {"waypoints", {{1, 2}}}, {"goal", {4, 5}}};
  EXPECT_THROW(path_from_report(flat, "flat"), Error);
  const std::string message = message_of(flat);
  EXPECT_NE(message.find("problem 'flat'"), std::string::npos) << message;
  EXPECT_NE(message.find("vertex 0"), std::string::npos) << message;
  EXPECT_NE(message.find("[x, y, z]"), std::string::npos) << message;
  EXPECT_NE(message_of({{"path", {{0, 0, "z"}}}}).find("vertex 0"), std::string::npos);
  EXPECT_NE(message_of({{"path", 3}}).find("not an array"), std::string::npos);
  EXPECT_NE(message_of({{"cost", 1}}).find("reports no path"), std::string::npos);
}

}  // namespace
}  // namespace columba::cli
