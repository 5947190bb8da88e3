#pragma once
// The scenario reader is the framework's JSON reader (columba/json_reader.hpp), whose messages
// read "scenario 'FILE': key 'threats[1].radius': must be > 0 (got -3)".

#include <string>

#include "columba/json_reader.hpp"

namespace columba::uav {

using columba::JsonReader;

// A number formatted for a message: shortest round-trip form.
inline std::string format_number(double value) { return JsonReader::format(value); }

}  // namespace columba::uav
