#include "mission_reader.hpp"

#include <charconv>
#include <cmath>
#include <optional>

#include "columba/error.hpp"
#include "format_io.hpp"

namespace columba::mission {

namespace {

// Text for a message: quoted, and cut short when long (a binary file's field).
std::string quoted(std::string_view text) {
  constexpr std::size_t kShown = 40;
  return "'" + std::string(text.substr(0, kShown)) + (text.size() > kShown ? "...'" : "'");
}

// The number that is the whole of text ("nan" and "inf" too), or none.
std::optional<double> whole_number(std::string_view text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) return std::nullopt;
  return value;
}

void check_range(const MissionReader& reader, const std::string& item, const char* key,
                 double value, double lowest, double highest) {
  if (!(value >= lowest && value <= highest))
    reader.fail(item, std::string(key) + " must be in [" + exact(lowest) + ", " + exact(highest) +
                          "] (got " + exact(value) + ")");
}

}  // namespace

void MissionReader::fail(const std::string& item, const std::string& what) const {
  throw usage_error("mission '" + file_ + "': " + item + ": " + what);
}

double MissionReader::number(std::string_view text, const std::string& item,
                             const char* key) const {
  const std::optional<double> value = whole_number(text);
  if (!value || !std::isfinite(*value))
    fail(item, std::string(key) + " must be a finite number (got " + quoted(text) + ")");
  return *value;
}

double MissionReader::parameter(std::string_view text, const std::string& item,
                                const char* key) const {
  const std::optional<double> value = whole_number(text);
  if (!value) fail(item, std::string(key) + " must be a number (got " + quoted(text) + ")");
  return *value;
}

long long MissionReader::integer(std::string_view text, const std::string& item,
                                 const char* key) const {
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end)
    fail(item, std::string(key) + " must be an integer (got " + quoted(text) + ")");
  return value;
}

ImportedVertex MissionReader::vertex(const std::string& item, double latitude, double longitude,
                                     double height, AltitudeReference reference) const {
  check_range(*this, item, "latitude", latitude, -90, 90);
  check_range(*this, item, "longitude", longitude, -180, 180);
  check_range(*this, item, "altitude", height, -kMaxHeightM, kMaxHeightM);
  return {latitude, longitude, height, reference, item};
}

}  // namespace columba::mission
