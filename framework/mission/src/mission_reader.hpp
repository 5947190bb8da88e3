#pragma once
// The strict reading every mission format shares, so that a .plan, a .waypoints, a KML, a
// GeoJSON and a GPX file are held to the same rules: a number is the whole of its text and
// finite (never "abc" read as 0, nor "nan"), a JSON value has its type (never "16" for 16, nor
// null for a latitude), an integer is an integer (16, never 16.5), and every vertex lies on the
// Earth at a height that keeps what is computed from it finite. Every failure is a usage error
//   mission 'FILE': ITEM: KEY ...
// naming the file, the item (its index in the file) and the key. Internal to the mission library.

#include <string>
#include <string_view>

#include "columba/json_reader.hpp"
#include "columba/mission/mission.hpp"

namespace columba::mission {

// The magnitude of a height (metres, whatever its reference) that a mission may give: a thousand
// kilometres, beyond any flight, and far below what would overflow a cost or a conversion.
inline constexpr double kMaxHeightM = 1e6;

class MissionReader {
 public:
  explicit MissionReader(std::string file) : file_(std::move(file)), json_("mission", file_) {}

  const std::string& file() const { return file_; }
  // For the JSON formats (.plan, GeoJSON): "mission 'FILE': key 'mission.items[2].command': ...".
  const JsonReader& json() const { return json_; }

  [[noreturn]] void fail(const std::string& item, const std::string& what) const;

  // The whole of `text` as a finite number, or as an integer; `item` and `key` name it.
  double number(std::string_view text, const std::string& item, const char* key) const;
  // The whole of `text` as a number of any value, NaN included (a parameter the path ignores).
  double parameter(std::string_view text, const std::string& item, const char* key) const;
  long long integer(std::string_view text, const std::string& item, const char* key) const;

  // A vertex once its coordinates are checked: latitude in [-90, 90], longitude in [-180, 180],
  // |height| <= kMaxHeightM.
  ImportedVertex vertex(const std::string& item, double latitude, double longitude, double height,
                        AltitudeReference reference) const;

 private:
  std::string file_;
  JsonReader json_;
};

}  // namespace columba::mission
