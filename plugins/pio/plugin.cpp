// The pio plugin library: PIO, QPIO and AOQPIO, which share their phases (pigeon_solver.cpp,
// swarm.cpp, landmark.cpp) and differ in their map-and-compass move and their options.

#include "components.hpp"

COLUMBA_PLUGIN(columba::pio::pio_component(), columba::pio::qpio_component(),
               columba::pio::aoqpio_component())
