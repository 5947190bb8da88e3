#pragma once
// The components of the constrained plugin, one per source file.

#include "columba/plugin.hpp"

namespace columba::constrained {

Component cec2006_g01();
Component cec2006_g04();
Component cec2006_g06();
Component cec2006_g07();
Component cec2006_g09();
Component cec2006_g10();
Component pressure_vessel();
Component welded_beam();

}  // namespace columba::constrained
