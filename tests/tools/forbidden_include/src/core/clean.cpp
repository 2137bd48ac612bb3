// Fixture for the include-graph check: core using only itself is allowed.
#include "openpost/core/units.hpp"
