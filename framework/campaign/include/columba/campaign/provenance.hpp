#pragma once
// Where a campaign's results come from, for the one provenance line of a results page: the builds
// and plugin versions as the records hold them, the machine, and when the newest record was
// written.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace columba::campaign {

struct RecordProvenance {
  std::vector<std::string> commits;           // each record's "commit", distinct, first seen first
  std::vector<std::string> columba_versions;  // "columba_version", likewise
  std::vector<std::string> plugins;           // "NAME VERSION" of each record's "plugins", sorted
};

// What the records say of their own making; a key a record lacks is left out.
RecordProvenance provenance_of(const std::vector<nlohmann::json>& records);

// This machine as `uname -srm` gives it, its hardware threads and its CPU model (from
// /proc/cpuinfo, where there is one): "Linux 6.1.0-18-amd64 x86_64, 2 cores, AMD EPYC 7B13".
std::string machine_description();

// The UTC date (YYYY-MM-DD) a file was last written: for a results file, which is only ever
// appended to, the date of its newest record.
std::string modification_date(const std::filesystem::path& file);

}  // namespace columba::campaign
