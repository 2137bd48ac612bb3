// Fixture for the include-graph check: math may not use sim, so this file must be reported.
#include "openpost/core/diagnostic.hpp"
#include "openpost/sim/phase_sequencer.hpp"
