// The constrained plugin: six problems of the CEC 2006 constrained suite and two engineering
// design classics, each with its constrained form, a penalised cost and its known optimum.

#include "components.hpp"

COLUMBA_PLUGIN(columba::constrained::cec2006_g01(), columba::constrained::cec2006_g04(),
               columba::constrained::cec2006_g06(), columba::constrained::cec2006_g07(),
               columba::constrained::cec2006_g09(), columba::constrained::cec2006_g10(),
               columba::constrained::pressure_vessel(), columba::constrained::welded_beam())
