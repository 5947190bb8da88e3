// The framework's JSON reader (columba/json_reader.hpp): every typed read and range check names
// the input and the key, and no value of the wrong type is read as another.

#include "columba/json_reader.hpp"

#include <gmock/gmock.h>

#include "columba/error.hpp"

namespace columba {
namespace {

using ::testing::HasSubstr;

template <class Read>
std::string error_of(Read&& read) {
  try {
    read();
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage()) << e.what();
    return e.what();
  }
  return "no error";
}

TEST(JsonReader, MessagesNameTheInputAndTheKey) {
  const JsonReader reader("mission", "a.plan");
  const auto item = nlohmann::json::parse(R"({"command": 16.5, "frame": "0", "lat": null})");
  EXPECT_EQ(error_of([&] { reader.integer(item, "items[2]", "command"); }),
            "mission 'a.plan': key 'items[2].command': must be an integer (got 16.5)");
  EXPECT_EQ(error_of([&] { reader.integer(item["frame"], "items[2].frame"); }),
            "mission 'a.plan': key 'items[2].frame': must be an integer (got string)");
  EXPECT_EQ(error_of([&] { reader.number(item["lat"], "items[2].lat"); }),
            "mission 'a.plan': key 'items[2].lat': must be a number (got null)");
  EXPECT_EQ(error_of([&] { reader.text(item, "", "command"); }),
            "mission 'a.plan': key 'command': must be a string (got number)");
}

TEST(JsonReader, AnIntegerBeyondLongLongIsRefused) {
  const JsonReader reader("run.json");
  EXPECT_THAT(error_of([&] { reader.integer(nlohmann::json(18446744073709551615ULL), "runs"); }),
              HasSubstr("run.json: key 'runs': must be an integer of at most 9223372036854775807"));
}

TEST(JsonReader, RangesSayTheBoundsAndTheValue) {
  const JsonReader reader("scenario", "s.json");
  EXPECT_EQ(error_of([&] { reader.require_range(95, "geo.origin[0]", "latitude_deg", -90, 90); }),
            "scenario 's.json': key 'geo.origin[0]': latitude_deg must be in [-90, 90] (got 95)");
  EXPECT_NO_THROW(reader.require_range(90, "geo.origin[0]", "latitude_deg", -90, 90));
  EXPECT_THAT(error_of([&] { reader.parse("{\"a\": 1, \"a\": 2}"); }),
              HasSubstr("scenario 's.json': line 1, column"));
}

}  // namespace
}  // namespace columba
