#pragma once
// NESC check-case 6 as the benchmarks fly it: a 1-slug sphere dropped from 30 000 ft over the
// rotating WGS-84 Earth (J2, 1976 atmosphere), 30 s with RK4 at DT = 0.1 s.

namespace openpost::bench {

inline constexpr const char* kCase6Deck = R"($GENDAT
  UNITS = 'ENGLISH', PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'US1976',
  GDLAT = 0.0, LONG = 0.0, ALTITO = 30000.0, VELR = 0.0,
  WGTSG = 32.174049, SREF = 0.1963495, AERO = 'LIFTDRAG', CDT = 'CD_SPHERE',
  INTEG = 'RK4', DT = 0.1, PRNC = 0.5, FESN = 100,
$END
$GENDAT  EVENT = 100, CRITR = 'TIME', VALUE = 30.0  $END
$TABLE   NAME = 'CD_SPHERE', ARGS = 'MACH', X = 0.0, 10.0, F = 0.1, 0.1  $END
)";

}  // namespace openpost::bench
