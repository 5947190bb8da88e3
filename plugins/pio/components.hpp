#pragma once
// The three components of the pio plugin library, one per source file.

#include "columba/plugin.hpp"

namespace columba::pio {

Component pio_component();
Component qpio_component();
Component aoqpio_component();

}  // namespace columba::pio
