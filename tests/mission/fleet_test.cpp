// A fleet's missions: every format written with several vehicles (one file per vehicle for .plan
// and .waypoints, one file with every vehicle for KML, GeoJSON and GPX), read back and scored as
// the fleet: the cost, every vehicle's waypoints and speed, min_separation, arrival_spread and
// feasibility of the decision vector the files were written from, to the formats' precision; and
// each refusal of a fleet's mission, naming the file and the path.

#include "columba/mission/fleet.hpp"

#include <gmock/gmock.h>

#include <cmath>

#include "columba/error.hpp"
#include "columba/mission/formats.hpp"
#include "columba/mission/import.hpp"
#include "fleet_problem.hpp"
#include "mission_test_support.hpp"

namespace columba::mission {
namespace {

using columba::test::read_file;
using columba::test::TempDir;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr double kCentimetre = 1e-5;  // in km

// examples/fleet/crossing.json: three vehicles whose straight lines cross, placed on the Earth.
fleet::FleetProblem crossing() {
  const auto file = columba::test::source_dir() / "examples/fleet/crossing.json";
  return fleet::FleetProblem(
      std::make_shared<const fleet::FleetModel>(fleet::build_fleet_model(
          fleet::load_fleet_scenario_file(file), std::nullopt, std::nullopt)),
      fleet::Selection{}, Vector());
}

// Every vehicle weaving across its straight line at altitudes that climb and fall, each at its
// own speed inside its range: no two vehicles alike.
Vector weaving_fleet(const fleet::FleetModel& m) {
  Vector x(m.dimension);
  for (int k = 0; k < m.vehicle_count(); ++k) {
    const uav::Model& v = m.vehicles[static_cast<std::size_t>(k)];
    const int w = v.waypoints, o = m.offsets[static_cast<std::size_t>(k)];
    for (int i = 0; i < w; ++i) {
      const double s = (i + 1.0) / (w + 1);
      x[o + i] = s * v.track_length;
      x[o + w + i] = (0.1 + 0.1 * k) * v.scenario.half_width * std::sin(7.0 * s + k);
      x[o + 2 * w + i] = v.scenario.z_min + (v.scenario.z_max - v.scenario.z_min) *
                                                (0.4 + 0.1 * k + 0.15 * std::cos(5 * s));
    }
    const auto& speed = m.scenario.vehicles[static_cast<std::size_t>(k)].speed;
    x[o + 3 * w] = speed.min + (0.3 + 0.2 * k) * (speed.max - speed.min);
  }
  return x;
}

// What run --mission-out FILE writes for a fleet: each vehicle its own FILE-NAME.EXT, or every
// vehicle in FILE.
void write_fleet(const nlohmann::json& report, Format format, const ExportOptions& options,
                 const std::filesystem::path& file) {
  const std::vector<Mission> missions = missions_from_fleet_report(report, "test");
  if (holds_fleet(format)) return write_missions(missions, format, options, file);
  for (const Mission& m : missions)
    write_mission(m, format, options, vehicle_file(file, m.name, "test"));
}

struct Case {
  Format format;
  std::optional<AltitudeReference> altitude;
};

class FleetRoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(FleetRoundTrip, EveryVehicleComesBackAndTheFleetScoresAsItsDecisionVector) {
  const auto problem = crossing();
  const fleet::FleetModel& m = *problem.model();
  const Vector x = weaving_fleet(m);
  const nlohmann::json report = problem.report(x);
  ExportOptions options;
  options.altitude = GetParam().altitude;
  const TempDir dir("mission_fleet_round_trip");
  const auto file = dir / (std::string("fleet") + extension(GetParam().format));
  write_fleet(report, GetParam().format, options, file);

  const Vector back = import_fleet_mission(problem, file, GetParam().format, {});
  ASSERT_EQ(back.size(), x.size());
  for (int k = 0; k < m.vehicle_count(); ++k) {
    const int o = m.offsets[static_cast<std::size_t>(k)], speed = o + m.speed_index(k);
    EXPECT_LT((back.segment(o, speed - o) - x.segment(o, speed - o)).cwiseAbs().maxCoeff(),
              kCentimetre)
        << "vehicle " << k;
    EXPECT_NEAR(back[speed], x[speed], 1e-15 * x[speed]) << "vehicle " << k;  // m/s exactly
  }
  const nlohmann::json again = problem.report(back);
  const double cost = report["cost"];
  EXPECT_NEAR(again["cost"].get<double>(), cost, 1e-6 * cost);
  EXPECT_NEAR(problem.evaluate(back), problem.evaluate(x), 1e-6 * cost);
  EXPECT_NEAR(again["min_separation"].get<double>(), report["min_separation"].get<double>(),
              kCentimetre);
  EXPECT_NEAR(again["arrival_spread"].get<double>(), report["arrival_spread"].get<double>(),
              1e-3);  // seconds: a centimetre at tens of metres a second
  EXPECT_EQ(again["feasible"], report["feasible"]);
  for (std::size_t k = 0; k < report["vehicles"].size(); ++k)
    EXPECT_NEAR(again["vehicles"][k]["cost"].get<double>(),
                report["vehicles"][k]["cost"].get<double>(),
                1e-6 * report["vehicles"][k]["cost"].get<double>());
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  return std::string(to_string(info.param.format)) + "_" +
         (info.param.altitude ? to_string(*info.param.altitude) : "default");
}

INSTANTIATE_TEST_SUITE_P(EveryFormat, FleetRoundTrip,
                         ::testing::Values(Case{Format::kPlan, AltitudeReference::kAmsl},
                                           Case{Format::kPlan, AltitudeReference::kTerrain},
                                           Case{Format::kWpl, AltitudeReference::kHome},
                                           Case{Format::kWpl, AltitudeReference::kTerrain},
                                           Case{Format::kKml, AltitudeReference::kAmsl},
                                           Case{Format::kKml, AltitudeReference::kTerrain},
                                           Case{Format::kGeoJson, std::nullopt},
                                           Case{Format::kGpx, std::nullopt}),
                         case_name);

// Waypoints that tie in u (on the bound u = L, as a swarm leaves them) are flown in index order;
// read back, their u differ by rounding, and the fleet keeps the order the file gives.
TEST(FleetTies, WaypointsOnTheBoundStayInTheirOrder) {
  const auto problem = crossing();
  const fleet::FleetModel& m = *problem.model();
  Vector x = weaving_fleet(m);
  for (int k = 0; k < m.vehicle_count(); ++k) {
    const uav::Model& v = m.vehicles[static_cast<std::size_t>(k)];
    const int o = m.offsets[static_cast<std::size_t>(k)];
    for (int i = v.waypoints - 4; i < v.waypoints; ++i) x[o + i] = v.track_length;
  }
  const nlohmann::json report = problem.report(x);
  for (const Format format : {Format::kPlan, Format::kGeoJson}) {
    const TempDir dir("mission_fleet_ties");
    const auto file = dir / (std::string("fleet") + extension(format));
    write_fleet(report, format, {}, file);
    const Vector back = import_fleet_mission(problem, file, format, {});
    EXPECT_NEAR(problem.evaluate(back), problem.evaluate(x), 1e-9 * problem.evaluate(x))
        << to_string(format);
    EXPECT_NEAR(problem.report(back)["min_separation"].get<double>(),
                report["min_separation"].get<double>(), kCentimetre)
        << to_string(format);
  }
}

// The refusals of a fleet's missions, each a usage error naming the file and the vehicle.
class FleetRefusals : public ::testing::Test {
 protected:
  FleetRefusals()
      : problem_(crossing()), report_(problem_.report(weaving_fleet(*problem_.model()))) {}

  void expect_refused(const std::filesystem::path& file, Format format,
                      const std::vector<std::string>& fragments) {
    try {
      import_fleet_mission(problem_, file, format, {});
      ADD_FAILURE() << file << " was read";
    } catch (const Error& e) {
      EXPECT_TRUE(e.is_usage()) << e.what();
      for (const auto& fragment : fragments) EXPECT_THAT(e.what(), HasSubstr(fragment));
    }
  }

  fleet::FleetProblem problem_;
  nlohmann::json report_;
  TempDir dir_{"mission_fleet_refusals"};
};

TEST_F(FleetRefusals, AVehiclesFileThatIsMissingIsNamed) {
  const auto file = dir_ / "fleet.plan";
  write_fleet(report_, Format::kPlan, {}, file);
  std::filesystem::remove(dir_ / "fleet-bravo.plan");
  expect_refused(file, Format::kPlan,
                 {"mission '" + (dir_ / "fleet-bravo.plan").string() + "' of vehicle 'bravo'",
                  "no such file", "FILE-NAME.plan"});
}

TEST_F(FleetRefusals, AFileWithAnotherVehiclesPathIsNamed) {
  const auto file = dir_ / "fleet.waypoints";
  write_fleet(report_, Format::kWpl, {}, file);
  std::filesystem::copy_file(dir_ / "fleet-charlie.waypoints", dir_ / "fleet-alpha.waypoints",
                             std::filesystem::copy_options::overwrite_existing);
  expect_refused(file, Format::kWpl,
                 {"mission '" + (dir_ / "fleet-alpha.waypoints").string() +
                  "' holds the path of vehicle 'charlie' (its start and goal), not of "
                  "vehicle 'alpha'"});
}

TEST_F(FleetRefusals, AFileWithTooFewOrUnknownVehiclesIsNamed) {
  nlohmann::json two = report_;
  two["vehicles"].erase(1);
  const auto kml = dir_ / "two.kml";
  write_fleet(two, Format::kKml, {}, kml);
  expect_refused(kml, Format::kKml,
                 {"mission '" + kml.string() +
                  "' holds 2 paths, problem 'uav_fleet' has 3 "
                  "vehicles (alpha, bravo, charlie)"});
  nlohmann::json renamed = report_;
  renamed["vehicles"][2]["name"] = "delta";
  const auto gpx = dir_ / "renamed.gpx";
  write_fleet(renamed, Format::kGpx, {}, gpx);
  expect_refused(gpx, Format::kGpx,
                 {"mission '" + gpx.string() +
                  "': path 2 ('delta') names no vehicle of problem "
                  "'uav_fleet' (alpha, bravo, charlie)"});
  nlohmann::json twice = report_;
  twice["vehicles"][2]["name"] = "alpha";
  const auto geojson = dir_ / "twice.geojson";
  write_fleet(twice, Format::kGeoJson, {}, geojson);
  expect_refused(geojson, Format::kGeoJson,
                 {"path 2 ('alpha'): vehicle 'alpha' has a path already (path 0 ('alpha'))"});
}

TEST_F(FleetRefusals, AMissionWithoutASpeedIsRefused) {
  nlohmann::json slow = report_;
  for (auto& vehicle : slow["vehicles"]) vehicle.erase("speed");
  const auto file = dir_ / "nospeed.plan";
  write_fleet(slow, Format::kPlan, {}, file);
  expect_refused(
      file, Format::kPlan,
      {"nospeed-alpha.plan' sets no speed for vehicle 'alpha'", "MAV_CMD_DO_CHANGE_SPEED"});
  EXPECT_THAT(read_file(dir_ / "nospeed-alpha.plan"), Not(HasSubstr("\"command\": 178")));
}

TEST(FleetFiles, TheSpeedIsWrittenAsEachFormatSaysIt) {
  const auto problem = crossing();
  const nlohmann::json report = problem.report(weaving_fleet(*problem.model()));
  const TempDir dir("mission_fleet_speed");
  write_fleet(report, Format::kPlan, {}, dir / "f.plan");
  EXPECT_THAT(read_file(dir / "f-alpha.plan"), HasSubstr("\"command\": 178"));
  write_fleet(report, Format::kKml, {}, dir / "f.kml");
  EXPECT_THAT(read_file(dir / "f.kml"), HasSubstr("<name>alpha</name>"));
  EXPECT_THAT(read_file(dir / "f.kml"), HasSubstr("<Data name=\"speed_mps\"><value>"));
  write_fleet(report, Format::kGpx, {}, dir / "f.gpx");
  EXPECT_THAT(read_file(dir / "f.gpx"), HasSubstr("<columba:speed_mps>"));
  const std::vector<ImportedPath> paths = read_missions(dir / "f.gpx", Format::kGpx);
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(paths[1].name, "bravo");
  EXPECT_EQ(paths[0].speed_mps, 1000 * report["vehicles"][0]["speed"].get<double>());
}

}  // namespace
}  // namespace columba::mission
