// GDAL and PROJ are loaded only by the commands that need them (columba/internal/
// sibling_library.hpp): the dynamic loader's own trace (LD_DEBUG=files, glibc) lists every object
// a command maps.

#include "cli_test_support.hpp"

namespace columba::test {
namespace {

bool maps(const CommandResult& r, const std::string& library) {
  return r.err.find(library) != std::string::npos;
}

CommandResult traced(const std::string& arguments) {
  return run_command("LD_DEBUG=files " + shell_quoted(cli()) + " " + arguments);
}

TEST(StartUp, ARunOnAnAnalyticMapLoadsNeitherGdalNorProj) {
  const auto r = traced("run --problem uav_path --solver pso --budget-evals 200 --seed 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(maps(r, "libgdal")) << "GDAL loaded by a run that reads no raster";
  EXPECT_FALSE(maps(r, "libproj")) << "PROJ loaded by a run that writes no mission";
  EXPECT_FALSE(maps(r, "libcolumba_mission_io.so"));
}

TEST(StartUp, ARasterScenarioLoadsGdalThroughTheRasterLibrary) {
  const auto scenario = source_dir() / "campaigns" / "scenarios" / "christmas.json";
  const auto r = traced("run --problem uav_path --problem-opt " +
                        shell_quoted("scenario=" + scenario.string()) +
                        " --solver pso --budget-evals 200 --seed 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(maps(r, "libcolumba_raster_io.so"));
  EXPECT_TRUE(maps(r, "libgdal"));
}

TEST(StartUp, AMissionIsWrittenThroughTheMissionLibrary) {
  TempDir dir("start_up_mission");
  const auto scenario = source_dir() / "examples" / "missions" / "map1_geo.json";
  const auto r = traced("run --problem uav_path --problem-opt " +
                        shell_quoted("scenario=" + scenario.string()) +
                        " --solver pso --budget-evals 200 --seed 1 --mission-out " +
                        shell_quoted((dir / "best.plan").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(maps(r, "libcolumba_mission_io.so"));
  EXPECT_TRUE(std::filesystem::exists(dir / "best.plan"));
}

}  // namespace
}  // namespace columba::test
