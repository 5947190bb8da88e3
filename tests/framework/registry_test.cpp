// The registry: loading the bundled plugins, names and kinds, the messages for unknown names,
// refusing ABI and Eigen-settings mismatches, skipping broken files, duplicate names, and objects
// that outlive it.

#include "columba/registry.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <link.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "columba/abi.hpp"
#include "columba/eigen_abi.hpp"
#include "columba/run.hpp"
#include "framework_test_support.hpp"
#include "test_support.hpp"

namespace columba {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::vector<std::string> kBenchmarks = {"sphere",   "rosenbrock", "rastrigin",      "ackley",
                                              "griewank", "schwefel",   "styblinski_tang"};

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const LoadFailure* failure_for(const Registry& registry, const std::string& filename) {
  for (const auto& failure : registry.failures())
    if (failure.file.filename() == filename) return &failure;
  return nullptr;
}

TEST(Registry, LoadsTheBundledSolverAndTheSevenBenchmarks) {
  const Registry& registry = test::bundled_registry();
  EXPECT_TRUE(registry.failures().empty()) << registry.failures().front().reason;
  EXPECT_TRUE(contains(registry.names(ComponentKind::solver), "pso"));
  for (const auto& name : kBenchmarks) {
    EXPECT_TRUE(contains(registry.names(ComponentKind::problem), name)) << name;
    const ComponentInfo& info = registry.find(ComponentKind::problem, name);
    EXPECT_EQ(info.kind, ComponentKind::problem);
    EXPECT_FALSE(info.version.empty()) << name;
    EXPECT_FALSE(info.summary.empty()) << name;
    EXPECT_EQ(fs::canonical(info.file.parent_path()), fs::canonical(test::plugin_dir())) << name;
    EXPECT_NE(info.options.find("dim"), nullptr) << name;
  }
}

TEST(Registry, NamesAreSeparatedByKind) {
  const Registry& registry = test::bundled_registry();
  EXPECT_FALSE(contains(registry.names(ComponentKind::problem), "pso"));
  EXPECT_FALSE(contains(registry.names(ComponentKind::solver), "sphere"));
  EXPECT_EQ(registry.find(ComponentKind::solver, "pso").kind, ComponentKind::solver);
}

TEST(Registry, UnknownSolverIsAUsageErrorListingTheKnownSolvers) {
  const Error e = test::expect_error([] { test::bundled_registry().make_solver("nosuch"); });
  EXPECT_TRUE(e.is_usage());
  EXPECT_THAT(e.what(), HasSubstr("unknown solver 'nosuch'"));
  EXPECT_THAT(e.what(), HasSubstr("pso"));
}

TEST(Registry, UnknownProblemListsTheProblemsNotTheSolvers) {
  const Error e = test::expect_error([] { test::bundled_registry().make_problem("pso"); });
  EXPECT_TRUE(e.is_usage());
  const std::string message = e.what();
  EXPECT_THAT(message, HasSubstr("unknown problem 'pso'; available: "));
  // The list itself, up to the end or the note about failed files.
  std::string list = message.substr(message.find("available: ") + 11);
  list = list.substr(0, list.find(" ("));
  std::vector<std::string> available;
  for (std::size_t start = 0, comma = 0; comma != std::string::npos; start = comma + 2) {
    comma = list.find(", ", start);
    available.push_back(list.substr(start, comma - start));
  }
  for (const auto& name : kBenchmarks) EXPECT_TRUE(contains(available, name)) << name;
  EXPECT_FALSE(contains(available, "pso"));
  EXPECT_EQ(available, test::bundled_registry().names(ComponentKind::problem));
}

TEST(Registry, MakesComponentsWithResolvedOptions) {
  const Registry& registry = test::bundled_registry();
  const auto problem = registry.make_problem("rastrigin", {{"dim", "7"}});
  EXPECT_EQ(problem->dimension(), 7);
  EXPECT_EQ(problem->name(), "rastrigin");
  EXPECT_EQ(registry.make_problem("sphere")->dimension(), 30);  // the declared default
  const Options pso = registry.resolve_options(ComponentKind::solver, "pso", nullptr);
  EXPECT_EQ(pso.integer("population"), 150);
  // iterations may be left unset (200 without a budget, else until the budget).
  EXPECT_TRUE(!pso.has("iterations") || pso.integer("iterations") == 200);
  EXPECT_DOUBLE_EQ(pso.real("w"), 0.7298);
  EXPECT_DOUBLE_EQ(pso.real("c1"), 1.49618);
  EXPECT_DOUBLE_EQ(pso.real("c2"), 1.49618);
  EXPECT_DOUBLE_EQ(pso.real("vmax_fraction"), 0.5);
}

TEST(Registry, OptionErrorsNameThePluginAndTheValidOptions) {
  const Error e = test::expect_error([] {
    test::bundled_registry().make_solver("pso", {{"populaton", 10}});
  });
  EXPECT_TRUE(e.is_usage());
  EXPECT_THAT(e.what(), HasSubstr("solver 'pso'"));
  EXPECT_THAT(e.what(), HasSubstr("unknown option 'populaton'"));
  EXPECT_THAT(e.what(), HasSubstr("population, iterations, w, c1, c2, vmax_fraction"));
  const Error range = test::expect_error([] {
    test::bundled_registry().make_problem("sphere", {{"dim", 0}});
  });
  EXPECT_TRUE(range.is_usage());
  EXPECT_THAT(range.what(), HasSubstr("problem 'sphere': option 'dim' must be in [1, 100000]"));
}

TEST(Registry, RefusesAPluginBuiltAgainstAnotherAbiNamingTheFileAndBothVersions) {
  const Registry registry({test::test_plugin_dir("abi")});
  EXPECT_TRUE(registry.components().empty());
  ASSERT_EQ(registry.failures().size(), 1u);
  const LoadFailure& failure = registry.failures().front();
  EXPECT_EQ(failure.file, test::test_plugin_dir("abi") / "columba_test_abi_mismatch.so");
  EXPECT_THAT(failure.reason, HasSubstr("ABI version 999"));
  EXPECT_THAT(failure.reason, HasSubstr("ABI version " + std::to_string(kAbiVersion)));
  const Error e = test::expect_error([&] { registry.make_solver("from_the_future"); });
  EXPECT_THAT(e.what(), HasSubstr("1 plugin file(s) failed to load"));
}

// The test plugin is built with -DEIGEN_MAX_ALIGN_BYTES=32; this tree with Eigen's defaults (16
// on x86-64, and plain malloc unless GCC's ASan is on).
TEST(Registry, RefusesAPluginBuiltWithOtherEigenSettingsNamingBothValuesAndTheFix) {
  const Registry registry({test::test_plugin_dir("eigen")});
  EXPECT_TRUE(registry.components().empty());
  ASSERT_EQ(registry.failures().size(), 1u);
  const LoadFailure& failure = registry.failures().front();
  EXPECT_EQ(failure.file, test::test_plugin_dir("eigen") / "columba_test_eigen_mismatch.so");
  EXPECT_THAT(failure.reason, HasSubstr("was built with Eigen settings that differ"));
  EXPECT_THAT(failure.reason, HasSubstr("EIGEN_MAX_ALIGN_BYTES=32 where Columba has " +
                                        std::to_string(kEigenAbi.max_align_bytes) + " ("));
  EXPECT_THAT(failure.reason, HasSubstr("-mavx"));
  if (kEigenAbi.malloc_already_aligned == 1) {
    EXPECT_THAT(failure.reason, HasSubstr("EIGEN_MALLOC_ALREADY_ALIGNED=0 where Columba has 1"));
  }
  EXPECT_THAT(failure.reason, HasSubstr("rebuild the plugin with the compiler flags"));
  const Error e = test::expect_error([&] { registry.make_solver("misaligned"); });
  EXPECT_THAT(e.what(), HasSubstr("1 plugin file(s) failed to load"));
}

TEST(EigenAbi, EachDifferingSettingIsNamedAloneAndEqualSettingsPass) {
  const EigenAbi columba{1, 16, 16};
  EXPECT_EQ(eigen_abi_mismatch(columba, columba), std::nullopt);
  const auto sanitizer = eigen_abi_mismatch({0, 16, 16}, columba);
  ASSERT_TRUE(sanitizer.has_value());
  EXPECT_THAT(*sanitizer, HasSubstr("EIGEN_MALLOC_ALREADY_ALIGNED=0 where Columba has 1 ("));
  EXPECT_THAT(*sanitizer, HasSubstr("-fsanitize=address"));
  EXPECT_THAT(*sanitizer, Not(HasSubstr("EIGEN_MAX_ALIGN_BYTES=")));
  const auto avx512 = eigen_abi_mismatch({0, 64, 64}, columba);
  ASSERT_TRUE(avx512.has_value());
  EXPECT_THAT(*avx512, HasSubstr("EIGEN_MAX_ALIGN_BYTES=64 where Columba has 16"));
  EXPECT_THAT(*avx512, HasSubstr("EIGEN_MAX_STATIC_ALIGN_BYTES=64 where Columba has 16"));
}

TEST(Registry, ReportsEveryBrokenFileAndStillLoadsTheSoundOneBesideThem) {
  const fs::path folder = test::test_plugin_dir("broken");
  const Registry registry({folder});
  EXPECT_EQ(registry.names(ComponentKind::solver), std::vector<std::string>{"survivor"});
  EXPECT_EQ(registry.failures().size(), 4u);
  for (const auto& failure : registry.failures()) {
    EXPECT_EQ(failure.file.parent_path(), folder);
    EXPECT_FALSE(failure.reason.empty()) << failure.file;
  }
  const LoadFailure* text = failure_for(registry, "broken.so");
  ASSERT_NE(text, nullptr);
  EXPECT_THAT(text->reason, HasSubstr("cannot be loaded"));
  EXPECT_THAT(text->reason, HasSubstr("ELF"));  // the loader's own message
  const LoadFailure* truncated = failure_for(registry, "truncated.so");
  ASSERT_NE(truncated, nullptr);
  EXPECT_THAT(truncated->reason, HasSubstr("is truncated"));  // caught before dlopen
  const LoadFailure* foreign = failure_for(registry, "not_a_plugin.so");
  ASSERT_NE(foreign, nullptr);
  EXPECT_THAT(foreign->reason, HasSubstr("is not a Columba plugin"));
  const LoadFailure* throwing = failure_for(registry, "columba_test_throwing_descriptor.so");
  ASSERT_NE(throwing, nullptr);
  EXPECT_THAT(throwing->reason, HasSubstr("deliberate failure while building the descriptor"));
  const auto solver = registry.make_solver("survivor");
  EXPECT_EQ(solver->name(), "random_search");
}

TEST(Registry, APluginThatThrowsAnErrorWhileDescribingItselfIsSkippedToo) {
  // A plugin bug (an option declared twice throws columba::Error from its OptionSet) must not
  // take the registry, and so every other plugin, down with it.
  const Registry registry({test::test_plugin_dir("misdeclared"), test::test_plugin_dir("probes")});
  ASSERT_EQ(registry.failures().size(), 1u);
  EXPECT_EQ(registry.failures().front().file.filename(), "columba_test_misdeclared.so");
  EXPECT_THAT(registry.failures().front().reason, HasSubstr("declared twice"));
  const auto solvers = registry.names(ComponentKind::solver);
  EXPECT_FALSE(contains(solvers, "misdeclared"));
  EXPECT_TRUE(contains(solvers, "random_search"));
}

TEST(Registry, TwoPluginsWithTheSameNameAreAnErrorNamingBothFiles) {
  const fs::path folder = test::test_plugin_dir("duplicate");
  const Error e = test::expect_error([&] { const Registry registry({folder}); });
  EXPECT_THAT(e.what(), HasSubstr("solver 'twin'"));
  EXPECT_THAT(e.what(), HasSubstr((folder / "columba_test_twin_a.so").string()));
  EXPECT_THAT(e.what(), HasSubstr((folder / "columba_test_twin_b.so").string()));
}

TEST(Registry, TheSameFileReachedTwiceIsLoadedOnce) {
  const test::TempDir linked("registry_symlink");
  const fs::path probes = test::test_plugin_dir("probes") / "columba_test_probes.so";
  fs::create_symlink(probes, linked / "columba_test_probes.so");
  const Registry registry(
      {test::test_plugin_dir("probes"), test::test_plugin_dir("probes"), linked.path()});
  EXPECT_EQ(registry.names(ComponentKind::solver),
            (std::vector<std::string>{"random_search", "far_corner"}));
  EXPECT_TRUE(registry.failures().empty());
}

TEST(Registry, DefaultSearchPathIsTheBundledFolderThenColumbaPluginPath) {
  ASSERT_EQ(::setenv("COLUMBA_PLUGIN_PATH", "/first/folder::/second/folder:", 1), 0);
  const auto folders = Registry::default_search_path();
  ::unsetenv("COLUMBA_PLUGIN_PATH");
  ASSERT_EQ(folders.size(), 3u);
  EXPECT_EQ(fs::canonical(folders[0]), fs::canonical(test::plugin_dir()));
  EXPECT_EQ(folders[1], "/first/folder");
  EXPECT_EQ(folders[2], "/second/folder");
  EXPECT_EQ(Registry::default_search_path().size(), 1u);
}

bool library_mapped(const std::string& filename) {
  struct Search {
    std::string name;
    bool found = false;
  } search{filename};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        auto* s = static_cast<Search*>(data);
        if (info->dlpi_name && fs::path(info->dlpi_name).filename() == s->name) s->found = true;
        return 0;
      },
      &search);
  return search.found;
}

TEST(Registry, ObjectsItMadeOutliveIt) {
  std::shared_ptr<Solver> solver;
  std::shared_ptr<Problem> problem;
  {
    const Registry registry({test::test_plugin_dir("probes"), test::test_plugin_dir("faulty")});
    solver = registry.make_solver("random_search", {{"batch", 4}, {"iterations", 3}});
    problem = registry.make_problem("inf_cost", {{"from", 1.0}, {"declared", true}});
  }
  EXPECT_TRUE(library_mapped("columba_test_probes.so"));
  EXPECT_TRUE(library_mapped("columba_test_faulty.so"));
  EXPECT_EQ(solver->name(), "random_search");
  EXPECT_TRUE(problem->may_return_infinity());
  const Result result = run_solver(*problem, *solver, {}, RunSettings{});
  EXPECT_EQ(result.evaluations, 12);
  EXPECT_EQ(result.iterations, 3);
  EXPECT_LT(result.best_cost, 2.0);
}

TEST(Registry, MovedRegistryKeepsItsComponents) {
  Registry moved({test::test_plugin_dir("probes")});
  const Registry registry(std::move(moved));
  EXPECT_EQ(registry.names(ComponentKind::solver).size(), 2u);
  EXPECT_EQ(registry.make_solver("far_corner")->name(), "far_corner");
}

}  // namespace
}  // namespace columba
