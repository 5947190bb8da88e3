// The mission commands end to end through the built binary: run --mission-out, export (one run,
// every format, a campaign's best per pipeline) and evaluate --mission scoring what was written.

#include <gmock/gmock.h>

#include "mission_test_support.hpp"

namespace columba::mission {
namespace {

using columba::test::read_file;
using columba::test::run_command;
using columba::test::TempDir;
using ::testing::HasSubstr;
using ::testing::Not;

columba::test::CommandResult columba_cli(const std::string& arguments) {
  return run_command("COLUMBA_PLUGIN_PATH= " + columba::test::cli() + " " + arguments);
}

std::string scenario(const std::string& name) {
  return (columba::test::source_dir() / "examples/missions" / (name + ".json")).string();
}

std::string run_line(const std::string& name) {
  return "run --problem uav_path --problem-opt scenario=" + scenario(name) +
         " --solver pso --budget-evals 400 --seed 3 --threads 1";
}

TEST(CliMission, RunWritesAMissionThatEvaluateScoresAtTheRunsCost) {
  const TempDir dir("cli_mission_run");
  const auto record = dir / "run.json", plan = dir / "best.plan";
  const auto r = columba_cli(run_line("map1_geo") + " --json " + record.string() +
                             " --mission-out " + plan.string() + " --altitude terrain");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out,
              HasSubstr("wrote " + plan.string() + " (plan, 32 vertices, 3 no-fly circles)"));
  const double cost = nlohmann::json::parse(read_file(record))["best_cost"].get<double>();
  const auto e =
      columba_cli("evaluate --problem uav_path --problem-opt scenario=" + scenario("map1_geo") +
                  " --mission " + plan.string());
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NEAR(nlohmann::json::parse(e.out)["cost"].get<double>(), cost, 1e-6 * cost);
}

TEST(CliMission, ExportWritesEveryFormatOfARasterScenario) {
  const TempDir dir("cli_mission_export");
  const auto record = dir / "run.json";
  ASSERT_EQ(columba_cli(run_line("christmas_geo") + " --json " + record.string()).exit_code, 0);
  const auto out = dir / "missions";
  const auto r =
      columba_cli("export " + record.string() + " --out " + out.string() + " --format all");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* ext : {".plan", ".waypoints", ".kml", ".geojson", ".gpx"}) {
    const auto file = out / (std::string("mission") + ext);
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    const auto e = columba_cli("evaluate --problem uav_path --problem-opt scenario=" +
                               scenario("christmas_geo") + " --mission " + file.string());
    EXPECT_EQ(e.exit_code, 0) << ext << ": " << e.err;
  }
}

TEST(CliMission, ExportTakesTheBestRunOfEachPipeline) {
  const TempDir dir("cli_mission_best");
  std::string lines;
  for (const auto& [seed, label] :
       {std::pair{"1", "pso"}, std::pair{"2", "pso"}, std::pair{"3", "other"}}) {
    const auto record = dir / (std::string("r") + seed + ".json");
    ASSERT_EQ(columba_cli("run --problem uav_path --problem-opt scenario=" + scenario("map1_geo") +
                          " --solver pso --budget-evals 300 --threads 1 --seed " + seed +
                          " --json " + record.string())
                  .exit_code,
              0);
    nlohmann::json r = nlohmann::json::parse(read_file(record));
    r["problem_label"] = "map1_geo";
    r["pipeline_label"] = label;
    lines += r.dump() + "\n";
  }
  columba::test::write_file(dir / "results.jsonl", lines);
  const auto out = dir / "best";
  const auto r = columba_cli("export " + (dir / "results.jsonl").string() +
                             " --best-per-pipeline --format plan --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out / "map1_geo__pso.plan"));
  EXPECT_TRUE(std::filesystem::exists(out / "map1_geo__other.plan"));
  const auto many = columba_cli("export " + (dir / "results.jsonl").string() + " --out x.plan");
  EXPECT_EQ(many.exit_code, 2);
  EXPECT_THAT(many.err, HasSubstr("holds 3 runs; give --best-per-pipeline"));
}

TEST(CliMission, AScenarioWithoutGeoIsRefusedNamingTheKey) {
  const TempDir dir("cli_mission_nogeo");
  const auto r = columba_cli(
      "run --problem uav_path --problem-opt map=map1 --solver pso --budget-evals 100 --threads 1 "
      "--mission-out " +
      (dir / "m.plan").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("add to the scenario \"geo\": {\"origin\""));
  const auto bad =
      columba_cli(run_line("map1_geo") + " --mission-out " + (dir / "m.docx").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("cannot tell the format from the extension '.docx'"));
}

// Every format that --format all writes is checked against --altitude before anything is
// written (by run, before it runs), so a reference one of them cannot hold writes no file at all.
TEST(CliMission, AnAltitudeOneFormatCannotHoldWritesNothing) {
  const TempDir dir("cli_mission_all_terrain");
  const auto record = dir / "run.json", folder = dir / "allx";
  ASSERT_EQ(columba_cli(run_line("map1_geo") + " --json " + record.string()).exit_code, 0);
  for (const std::string& command : {run_line("map1_geo") + " --mission-out " + folder.string(),
                                     "export " + record.string() + " --out " + folder.string()}) {
    const auto r = columba_cli(command + " --format all --altitude terrain");
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_THAT(r.err, HasSubstr("--altitude terrain: GeoJSON heights are above the WGS 84"));
    EXPECT_THAT(r.out, Not(HasSubstr("wrote")));
    EXPECT_FALSE(std::filesystem::exists(folder)) << command;
  }
}

}  // namespace
}  // namespace columba::mission

namespace columba::mission {
namespace {

// The uav_path scenario of one vehicle of a fleet scenario: the world, the vehicle's endpoints
// and W.
nlohmann::json vehicle_scenario(nlohmann::json fleet, const nlohmann::json& vehicle) {
  for (const char* key : {"vehicles", "speed", "separation", "arrival"}) fleet.erase(key);
  fleet["start"] = vehicle["start"];
  fleet["goal"] = vehicle["goal"];
  fleet["waypoints"] = vehicle["waypoints"];
  return fleet;
}

TEST(CliMission, RunWritesOneMissionPerVehicleThatUavPathScoresAtTheVehiclesCost) {
  const TempDir dir("cli_mission_fleet");
  const auto record = dir / "run.json";
  const std::string fleet = (columba::test::source_dir() / "examples/fleet/crossing.json").string();
  const auto r = columba_cli("run --problem uav_fleet --problem-opt scenario=" + fleet +
                             " --solver pso --budget-evals 400 --seed 3 --threads 1 --json " +
                             record.string() + " --mission-out " + (dir / "fleet.plan").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(read_file(record))["report"];
  const nlohmann::json scenario = nlohmann::json::parse(read_file(fleet));
  ASSERT_EQ(report["vehicles"].size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const nlohmann::json& vehicle = report["vehicles"][k];
    const std::string name = vehicle["name"];
    const auto plan = dir / ("fleet-" + name + ".plan");
    EXPECT_THAT(r.out, HasSubstr("wrote " + plan.string() + " (plan, 14 vertices"));
    const auto single = dir / (name + ".json");
    columba::test::write_file(single, vehicle_scenario(scenario, scenario["vehicles"][k]).dump());
    const auto e =
        columba_cli("evaluate --problem uav_path --problem-opt scenario=" + single.string() +
                    " --mission " + plan.string());
    ASSERT_EQ(e.exit_code, 0) << e.err;
    const double cost = vehicle["cost"];
    EXPECT_NEAR(nlohmann::json::parse(e.out)["cost"].get<double>(), cost, 1e-6 * cost) << name;
  }
}

}  // namespace
}  // namespace columba::mission

namespace columba::mission {
namespace {

// The fleet end to end: run --mission-out writes each vehicle's plan, export --format all every
// format, and evaluate --mission reads each back as the fleet, at the run's cost.
TEST(CliMission, EvaluateReadsAFleetsMissionsBackAtTheRunsCost) {
  const TempDir dir("cli_mission_fleet_evaluate");
  const auto record = dir / "run.json";
  const std::string fleet = (columba::test::source_dir() / "examples/fleet/crossing.json").string();
  const std::string problem = "--problem uav_fleet --problem-opt scenario=" + fleet;
  ASSERT_EQ(columba_cli("run " + problem +
                        " --solver pso --budget-evals 400 --seed 4 --threads 1 --json " +
                        record.string() + " --mission-out " + (dir / "fleet.plan").string())
                .exit_code,
            0);
  const nlohmann::json report = nlohmann::json::parse(read_file(record))["report"];
  const auto all = dir / "all";
  const auto r = columba_cli("export " + record.string() + " --out " + all.string() +
                             " --format all --altitude amsl");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("wrote " + (all / "mission.kml").string() +
                               " (kml, 3 vehicles, 42 vertices, 3 no-fly circles)"));
  std::vector<std::filesystem::path> missions{dir / "fleet.plan"};
  for (const char* ext : {".plan", ".waypoints", ".kml", ".geojson", ".gpx"})
    missions.push_back(all / (std::string("mission") + ext));
  for (const auto& mission : missions) {
    const auto e = columba_cli("evaluate " + problem + " --mission " + mission.string());
    ASSERT_EQ(e.exit_code, 0) << mission << ": " << e.err;
    const nlohmann::json back = nlohmann::json::parse(e.out);
    EXPECT_NEAR(back["cost"].get<double>(), report["cost"].get<double>(),
                1e-9 * report["cost"].get<double>())
        << mission;
    EXPECT_NEAR(back["min_separation"].get<double>(), report["min_separation"].get<double>(), 1e-8)
        << mission;
    EXPECT_EQ(back["feasible"], report["feasible"]) << mission;
    ASSERT_EQ(back["vehicles"].size(), 3u);
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_NEAR(back["vehicles"][k]["speed"].get<double>(),
                  report["vehicles"][k]["speed"].get<double>(), 1e-15)
          << mission << " " << k;
  }
}

}  // namespace
}  // namespace columba::mission
