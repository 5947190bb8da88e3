// The names of mission settings (columba/choice_names.hpp): each is read back to its value,
// printed as itself, and an unknown one is refused with every valid name in the table's order.

#include <gmock/gmock.h>

#include <functional>
#include <string>

#include "columba/choice_names.hpp"
#include "columba/error.hpp"
#include "columba/mission/formats.hpp"

namespace columba::mission {
namespace {

std::string usage_message(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage()) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(Choices, EveryFormatComesBackFromItsNameAndItsExtensions) {
  for (const FormatName& f : kFormats) {
    EXPECT_EQ(parse_format(f.name, "--format"), f.value) << f.name;
    EXPECT_STREQ(to_string(f.value), f.name);
    EXPECT_EQ(format_of(std::string("m") + extension(f.value)), f.value) << f.name;
    if (f.other_extension != nullptr) {
      EXPECT_EQ(format_of(std::string("m") + f.other_extension), f.value) << f.name;
    }
  }
}

TEST(Choices, EveryAltitudeReferenceComesBackFromItsName) {
  for (const auto& a : kAltitudeReferences) {
    EXPECT_EQ(parse_altitude_reference(a.name, "--altitude"), a.value) << a.name;
    EXPECT_STREQ(to_string(a.value), a.name);
  }
}

TEST(Choices, AnUnknownNameIsRefusedWithEveryValidOne) {
  EXPECT_EQ(usage_message([] { parse_format("docx", "--format"); }),
            "--format: 'docx' is not a mission format (plan, wpl, kml, geojson, gpx)");
  EXPECT_EQ(usage_message([] { parse_altitude_reference("sea", "--altitude"); }),
            "--altitude: 'sea' is not an altitude reference (amsl, home, terrain)");
  EXPECT_EQ(usage_message([] { format_of("m.docx"); }),
            "mission 'm.docx': cannot tell the format from the extension '.docx' (.plan, "
            ".waypoints or .txt, .kml, .geojson or .json, .gpx); give --format");
  ExportOptions vehicle;
  vehicle.vehicle = "car";
  EXPECT_EQ(usage_message([&] { vehicle.validate(); }),
            "--vehicle: 'car' is not a vehicle type (multirotor, fixed_wing, vtol)");
  ExportOptions firmware;
  firmware.firmware = "inav";
  EXPECT_EQ(usage_message([&] { firmware.validate(); }),
            "--firmware: 'inav' is not a firmware type (px4, ardupilot, generic)");
}

}  // namespace
}  // namespace columba::mission
