// The plugin index: a file with a matching entry is opened only when one of its components is
// asked for; a stale entry (another size or time) or none means the file is opened while
// scanning; a broken file behind a forged entry fails when it is asked for, naming the file, and
// failures() (what `columba plugins` reports) opens it and lists it.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <link.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "columba/registry.hpp"
#include "framework_test_support.hpp"
#include "test_plugin_dirs.hpp"
#include "test_support.hpp"

namespace columba {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

bool mapped(const fs::path& file) {
  struct Search {
    fs::path file;
    bool found = false;
  } search{file};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        auto* s = static_cast<Search*>(data);
        if (info->dlpi_name && fs::path(info->dlpi_name) == s->file) s->found = true;
        return 0;
      },
      &search);
  return search.found;
}

nlohmann::json read_entry(const fs::path& plugin) {
  std::ifstream in(plugin.string() + ".index.json");
  return nlohmann::json::parse(in);
}

void write_entry(const fs::path& plugin, const nlohmann::json& entry) {
  std::ofstream(plugin.string() + ".index.json") << entry.dump();
}

// A private copy of the probes plugin (solvers random_search and far_corner) with a fresh entry.
fs::path indexed_copy(const test::TempDir& dir) {
  const fs::path copy = dir / "columba_test_probes.so";
  fs::copy_file(test::test_plugin_dir("probes") / "columba_test_probes.so", copy);
  Registry::write_index_entry(copy);
  return copy;
}

TEST(RegistryIndex, AnIndexedFileIsOpenedOnlyWhenItsComponentIsAskedFor) {
  const test::TempDir dir("index_lazy");
  const fs::path copy = indexed_copy(dir);
  const nlohmann::json entry = read_entry(copy);
  EXPECT_EQ(entry["file"], "columba_test_probes.so");
  EXPECT_EQ(entry["size"], fs::file_size(copy));
  EXPECT_EQ(entry["components"].size(), 2u);
  const Registry registry({dir.path()});
  EXPECT_EQ(registry.names(ComponentKind::solver),
            (std::vector<std::string>{"random_search", "far_corner"}));
  EXPECT_FALSE(mapped(copy)) << "listing names must not open the file";
  EXPECT_EQ(registry.make_solver("far_corner")->name(), "far_corner");
  EXPECT_TRUE(mapped(copy));
  EXPECT_EQ(registry.find(ComponentKind::solver, "random_search").version, "0.1.0");
}

TEST(RegistryIndex, AStaleEntryMeansTheFileIsOpenedWhileScanning) {
  const test::TempDir dir("index_stale");
  const fs::path copy = indexed_copy(dir);
  nlohmann::json entry = read_entry(copy);
  entry["size"] = entry["size"].get<std::int64_t>() + 1;
  entry["components"] = {{{"kind", "solver"}, {"name", "ghost"}}};
  write_entry(copy, entry);
  const Registry registry({dir.path()});
  EXPECT_TRUE(mapped(copy));
  EXPECT_EQ(registry.names(ComponentKind::solver),
            (std::vector<std::string>{"random_search", "far_corner"}));
}

TEST(RegistryIndex, AnEntryForAnotherAbiFileNameOrFormatIsStaleToo) {
  const std::vector<std::pair<std::string, nlohmann::json>> changes = {
      {"abi", 999}, {"file", "x.so"}, {"index", 2}, {"size", "big"}, {"components", "x"}};
  for (const auto& [field, value] : changes) {
    SCOPED_TRACE(field);
    const test::TempDir dir("index_other_" + field);
    const fs::path copy = indexed_copy(dir);
    nlohmann::json entry = read_entry(copy);
    entry["components"] = {{{"kind", "solver"}, {"name", "ghost"}}};
    entry[field] = value;
    write_entry(copy, entry);
    const Registry registry({dir.path()});
    EXPECT_EQ(registry.names(ComponentKind::solver),
              (std::vector<std::string>{"random_search", "far_corner"}));
  }
}

TEST(RegistryIndex, AnEntryNamingWhatTheFileNoLongerProvidesFailsWhenAskedFor) {
  const test::TempDir dir("index_wrong_names");
  const fs::path copy = indexed_copy(dir);
  nlohmann::json entry = read_entry(copy);
  entry["components"] = {{{"kind", "solver"}, {"name", "ghost"}}};
  write_entry(copy, entry);  // the stamp still matches: trusted
  const Registry registry({dir.path()});
  EXPECT_EQ(registry.names(ComponentKind::solver), std::vector<std::string>{"ghost"});
  const Error e = test::expect_error([&] { registry.make_solver("ghost"); });
  EXPECT_TRUE(e.is_usage());
  EXPECT_THAT(e.what(), HasSubstr(copy.string()));
  EXPECT_THAT(e.what(), HasSubstr("stale index entry"));
  // The file is open now, with what it really provides.
  EXPECT_EQ(registry.make_solver("random_search")->name(), "random_search");
}

TEST(RegistryIndex, ABrokenFileBehindAForgedEntryIsReportedWhenAskedForAndByFailures) {
  const test::TempDir dir("index_broken");
  const fs::path broken = dir / "columba_broken.so";
  std::ofstream(broken) << "not a library";
  EXPECT_THROW(Registry::write_index_entry(broken), Error);
  EXPECT_FALSE(fs::exists(broken.string() + ".index.json"));
  // Forge an entry whose stamp matches, as a file broken after indexing (same size and second).
  const fs::path copy = indexed_copy(dir);
  nlohmann::json entry = read_entry(copy);
  entry["file"] = broken.filename().string();
  entry["size"] = fs::file_size(broken);
  entry["components"] = {{{"kind", "problem"}, {"name", "phantom"}}};
  write_entry(broken, entry);
  fs::last_write_time(broken, fs::last_write_time(copy));
  const Registry registry({dir.path()});
  EXPECT_TRUE(registry.failures_so_far().empty()) << "the broken file must not have been opened";
  const Error e = test::expect_error([&] { registry.make_problem("phantom"); });
  EXPECT_THAT(e.what(), HasSubstr("problem 'phantom'"));
  EXPECT_THAT(e.what(), HasSubstr(broken.string()));
  EXPECT_THAT(e.what(), HasSubstr("cannot be loaded"));
  ASSERT_EQ(registry.failures().size(), 1u);
  EXPECT_EQ(registry.failures().front().file, broken);
}

TEST(RegistryIndex, FailuresOpensEveryIndexedFile) {
  const test::TempDir dir("index_all");
  const fs::path copy = indexed_copy(dir);
  const Registry registry({dir.path()});
  EXPECT_FALSE(mapped(copy));
  EXPECT_TRUE(registry.failures().empty());
  EXPECT_TRUE(mapped(copy));
  EXPECT_EQ(registry.components().size(), 2u);
}

}  // namespace
}  // namespace columba
