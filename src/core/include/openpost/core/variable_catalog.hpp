#pragma once
// The rows of the variable dictionary (variables.hpp): every named output variable, with POST's
// internal Fortran symbol where the manual's List of Symbols gives one (post-symbols.csv). Names
// the manual does not give are marked "(OpenPOST name)". The environment and trajectory rows are
// here; each vehicle model declares its own in catalog/<topic>_variables.hpp.

#include <array>
#include <string_view>

#include "openpost/core/array_concat.hpp"
#include "openpost/core/catalog/auxiliary_variables.hpp"
#include "openpost/core/catalog/frame_variables.hpp"
#include "openpost/core/catalog/heating_variables.hpp"
#include "openpost/core/catalog/propulsion_variables.hpp"
#include "openpost/core/catalog/steering_variables.hpp"
#include "openpost/core/catalog/trim_variables.hpp"
#include "openpost/core/variable_info.hpp"

namespace openpost::catalog {

using D = Dimension;
inline constexpr std::array kBaseVariables = std::to_array<VariableInfo>({
    // time
    {"TIME", D::time, "time", "time since the start of the trajectory (event 1)", ComputedAt::state},
    {"TDURP", D::time, "time", "time since the start of the current phase", ComputedAt::state},
    // position
    {"XI", D::length, "position", "inertial position, X component (ECI: x through Greenwich at t = 0)", ComputedAt::state},
    {"YI", D::length, "position", "inertial position, Y component (ECI)", ComputedAt::state},
    {"ZI", D::length, "position", "inertial position, Z component (ECI: along the spin axis)", ComputedAt::state},
    {"GCRAD", D::length, "position", "geocentric radius, distance from the planet's centre", ComputedAt::state},
    {"RS", D::length, "position", "radius of the oblate surface below the vehicle", ComputedAt::state},
    {"ALTITO", D::length, "position", "altitude above the oblate surface (geodetic height)", ComputedAt::state},
    {"HT", D::length, "position", "geopotential altitude, R_A h / (R_A + h) with R_A = (RE + RP)/2 and h = ALTITO (Eq. IV-6)", ComputedAt::state},
    {"GDLAT", D::angle, "position", "geodetic latitude", ComputedAt::state},
    {"GCLAT", D::angle, "position", "geocentric latitude", ComputedAt::state},
    {"LONG", D::angle, "position", "planet-relative longitude, positive East", ComputedAt::state},
    {"LONGI", D::angle, "position", "inertial longitude, from the ECI x axis", ComputedAt::state},
    // velocity
    {"VXI", D::speed, "velocity", "inertial velocity, X component (ECI)", ComputedAt::state},
    {"VYI", D::speed, "velocity", "inertial velocity, Y component (ECI)", ComputedAt::state},
    {"VZI", D::speed, "velocity", "inertial velocity, Z component (ECI)", ComputedAt::state},
    {"VELI", D::speed, "velocity", "magnitude of the inertial velocity", ComputedAt::state},
    {"GAMMAI", D::angle, "velocity", "inertial flight-path angle, positive up", ComputedAt::state},
    {"AZVELI", D::angle, "velocity", "azimuth of the inertial velocity, clockwise from North", ComputedAt::state},
    {"VRXI", D::speed, "velocity", "planet-relative velocity in the inertial frame, X component", ComputedAt::state},
    {"VRYI", D::speed, "velocity", "planet-relative velocity in the inertial frame, Y component", ComputedAt::state},
    {"VRZI", D::speed, "velocity", "planet-relative velocity in the inertial frame, Z component", ComputedAt::state},
    {"VELR", D::speed, "velocity", "magnitude of the planet-relative velocity", ComputedAt::state},
    {"GAMMAR", D::angle, "velocity", "planet-relative flight-path angle, positive up", ComputedAt::state},
    {"AZVELR", D::angle, "velocity", "azimuth of the planet-relative velocity, clockwise from North", ComputedAt::state},
    {"UR", D::speed, "velocity", "planet-relative velocity, North component (G frame)", ComputedAt::state},
    {"VR", D::speed, "velocity", "planet-relative velocity, East component (G frame)", ComputedAt::state},
    {"WR", D::speed, "velocity", "planet-relative velocity, down component (G frame)", ComputedAt::state},
    {"U", D::speed, "velocity", "inertial velocity, North component (G frame): [IG] V_I", ComputedAt::state},
    {"V", D::speed, "velocity", "inertial velocity, East component (G frame)", ComputedAt::state},
    {"W", D::speed, "velocity", "inertial velocity, down component (G frame)", ComputedAt::state},
    {"VAXI", D::speed, "velocity", "atmosphere-relative velocity in the inertial frame, X component", ComputedAt::state},
    {"VAYI", D::speed, "velocity", "atmosphere-relative velocity in the inertial frame, Y component", ComputedAt::state},
    {"VAZI", D::speed, "velocity", "atmosphere-relative velocity in the inertial frame, Z component", ComputedAt::state},
    {"UA", D::speed, "velocity", "atmosphere-relative velocity, North component (G frame): V_RG minus the wind", ComputedAt::state},
    {"VA", D::speed, "velocity", "atmosphere-relative velocity, East component (G frame)", ComputedAt::state},
    {"WA", D::speed, "velocity", "atmosphere-relative velocity, down component (G frame)", ComputedAt::state},
    {"VELA", D::speed, "velocity", "magnitude of the atmosphere-relative velocity (airspeed)", ComputedAt::state},
    {"GAMMAA", D::angle, "velocity", "atmosphere-relative flight-path angle, positive up", ComputedAt::state},
    {"AZVELA", D::angle, "velocity", "azimuth of the atmosphere-relative velocity, clockwise from North", ComputedAt::state},
    {"WXI", D::speed, "velocity", "wind velocity in the inertial frame, X component", ComputedAt::state},
    {"WYI", D::speed, "velocity", "wind velocity in the inertial frame, Y component", ComputedAt::state},
    {"WZI", D::speed, "velocity", "wind velocity in the inertial frame, Z component", ComputedAt::state},
    {"AZWT", D::angle, "velocity", "wind azimuth: where the horizontal wind blows to, clockwise from North, AZW + AZWB of Eq. IV-16 in [0, 360) deg; 0 in a calm", ComputedAt::state},
    {"UB", D::speed, "velocity", "atmosphere-relative velocity in the body frame, x component: [IB] V_A", ComputedAt::forces},
    {"VB", D::speed, "velocity", "atmosphere-relative velocity in the body frame, y component", ComputedAt::forces},
    {"WB", D::speed, "velocity", "atmosphere-relative velocity in the body frame, z component", ComputedAt::forces},
    // air data
    {"PRES", D::pressure, "air data", "atmospheric pressure", ComputedAt::state},
    {"DENS", D::density, "air data", "atmospheric density, times the scale factor ATMSCL", ComputedAt::state},
    {"TEMP", D::temperature, "air data", "atmospheric temperature (POST's ATEM)", ComputedAt::state},
    {"CS", D::speed, "air data", "speed of sound", ComputedAt::state},
    {"MACH", D::dimensionless, "air data", "Mach number, airspeed over the speed of sound", ComputedAt::state},
    {"DYNP", D::pressure, "air data", "dynamic pressure, rho V_A^2 / 2", ComputedAt::state},
    {"REYNO", D::dimensionless, "air data", "Reynolds number per reference length", ComputedAt::state},
    // attitude
    {"ALPHA", D::angle, "attitude", "angle of attack", ComputedAt::forces},
    {"BETA", D::angle, "attitude", "sideslip angle, positive nose left", ComputedAt::forces},
    {"BNKANG", D::angle, "attitude", "bank angle about the atmosphere-relative velocity", ComputedAt::forces},
    {"ALPTOT", D::angle, "attitude", "total angle of attack, between the body x axis and the relative wind", ComputedAt::forces},
    // forces and accelerations
    {"DRAG", D::force, "forces", "aerodynamic drag", ComputedAt::forces},
    {"LIFT", D::force, "forces", "aerodynamic lift", ComputedAt::forces},
    {"CD", D::dimensionless, "forces", "drag coefficient (OpenPOST name)", ComputedAt::forces},
    {"CL", D::dimensionless, "forces", "lift coefficient", ComputedAt::forces},
    {"CY", D::dimensionless, "forces", "side-force coefficient (OpenPOST name)", ComputedAt::forces},
    {"CA", D::dimensionless, "forces", "axial-force coefficient (OpenPOST name)", ComputedAt::forces},
    {"CN", D::dimensionless, "forces", "normal-force coefficient (OpenPOST name)", ComputedAt::forces},
    {"SIDE", D::force, "forces", "aerodynamic side force (OpenPOST name)", ComputedAt::forces},
    {"FAXB", D::force, "forces", "aerodynamic force in the body frame, X component", ComputedAt::forces},
    {"FAYB", D::force, "forces", "aerodynamic force in the body frame, Y component", ComputedAt::forces},
    {"FAZB", D::force, "forces", "aerodynamic force in the body frame, Z component", ComputedAt::forces},
    {"THRUST", D::force, "forces", "total rocket thrust of all engines", ComputedAt::forces},
    {"GXI", D::acceleration, "forces", "gravitational acceleration in the inertial frame, X component", ComputedAt::forces},
    {"GYI", D::acceleration, "forces", "gravitational acceleration in the inertial frame, Y component", ComputedAt::forces},
    {"GZI", D::acceleration, "forces", "gravitational acceleration in the inertial frame, Z component", ComputedAt::forces},
    {"ASM", D::acceleration, "forces", "magnitude of the sensed (non-gravitational) acceleration", ComputedAt::forces},
    {"AHORIZ", D::acceleration, "forces", "horizontal sensed acceleration: the magnitude of ASM's part normal to the geocentric radius, >= 0; AHORIZ^2 + AVERT^2 = ASM^2", ComputedAt::forces},
    {"AVERT", D::acceleration, "forces", "vertical sensed acceleration: ASM's component along the geocentric radius, positive up", ComputedAt::forces},
    {"ASXI", D::acceleration, "forces", "sensed acceleration in the inertial frame, X component", ComputedAt::forces},
    {"ASYI", D::acceleration, "forces", "sensed acceleration in the inertial frame, Y component", ComputedAt::forces},
    {"ASZI", D::acceleration, "forces", "sensed acceleration in the inertial frame, Z component", ComputedAt::forces},
    {"AXB", D::acceleration, "forces", "sensed acceleration in the body frame, X component", ComputedAt::forces},
    {"AYB", D::acceleration, "forces", "sensed acceleration in the body frame, Y component", ComputedAt::forces},
    {"AZB", D::acceleration, "forces", "sensed acceleration in the body frame, Z component", ComputedAt::forces},
    {"GMAG", D::acceleration, "forces", "magnitude of the gravitational acceleration (no centrifugal term) (OpenPOST name)", ComputedAt::forces},
    // vehicle
    {"WEIGHT", D::force, "vehicle", "gross vehicle weight, mass x g0", ComputedAt::state},
    {"MASS", D::mass, "vehicle", "vehicle mass", ComputedAt::state},
    {"WPROP", D::force, "vehicle", "weight of propellant remaining (POST's WPRP)", ComputedAt::state},
    {"WDOT", D::force_rate, "vehicle", "time rate of change of vehicle weight", ComputedAt::forces},
    // orbit
    {"SEMJAX", D::length, "orbit", "semimajor axis of the osculating conic", ComputedAt::state},
    {"ECCEN", D::dimensionless, "orbit", "eccentricity", ComputedAt::state},
    {"INC", D::angle, "orbit", "inclination", ComputedAt::state},
    {"LAN", D::angle, "orbit", "longitude of the ascending node", ComputedAt::state},
    {"ARGP", D::angle, "orbit", "argument of perigee", ComputedAt::state},
    {"TRUAN", D::angle, "orbit", "true anomaly", ComputedAt::state},
    {"ECOSTA", D::dimensionless, "orbit", "e cos(TRUAN) = p/r - 1, the eccentricity vector along the radius: with ESINTA, smooth through a circular orbit, where both are 0 (target them, not ECCEN = 0) (OpenPOST name)", ComputedAt::state},
    {"ESINTA", D::dimensionless, "orbit", "e sin(TRUAN) = h (r.V)/(mu r), the eccentricity vector 90 deg ahead of the radius (OpenPOST name)", ComputedAt::state},
    {"ALTA", D::length, "orbit", "apogee altitude, above the surface radius below the perigee, R_s(phi_p) (Eq. VII-1)", ComputedAt::state},
    {"ALTP", D::length, "orbit", "perigee altitude, above the surface radius below the perigee, R_s(phi_p) (Eq. VII-1)", ComputedAt::state},
    {"ENERGY", D::specific_energy, "orbit", "specific orbital energy, V_I^2/2 - mu/r (OpenPOST name)", ComputedAt::state},
    {"ANGMOM", D::specific_angular_momentum, "orbit", "angular momentum per unit mass, |r_I x V_I|", ComputedAt::state},
    {"SLRECT", D::length, "orbit", "semilatus rectum, h^2/mu (OpenPOST name)", ComputedAt::state},
    {"ARGV", D::angle, "orbit", "argument of vehicle (of latitude), from the ascending node", ComputedAt::state},
    {"ECCAN", D::angle, "orbit", "eccentric anomaly; hyperbolic anomaly F if hyperbolic", ComputedAt::state},
    {"MEAN", D::angle, "orbit", "mean anomaly; e sinh F - F if hyperbolic", ComputedAt::state},
    {"PERIOD", D::time, "orbit", "orbital period, NaN unless elliptic (OpenPOST name)", ComputedAt::state},
    {"TIMSP", D::time, "orbit", "time since perigee passage, negative before perigee if open", ComputedAt::state},
    {"TIMIP", D::time, "orbit", "time to the next perigee passage, NaN unless elliptic", ComputedAt::state},
    {"PGERAD", D::length, "orbit", "perigee radius", ComputedAt::state},
    {"APGRAD", D::length, "orbit", "apogee radius, infinite unless elliptic", ComputedAt::state},
    {"PGVEL", D::speed, "orbit", "inertial velocity at perigee", ComputedAt::state},
    {"APVEL", D::speed, "orbit", "inertial velocity at apogee, NaN unless elliptic", ComputedAt::state},
    {"VCIRC", D::speed, "orbit", "circular orbit speed at the current radius, sqrt(mu/r) (OpenPOST name)", ComputedAt::state},
    {"DVCIR", D::speed, "orbit", "velocity change required to circularize the orbit at the current radius", ComputedAt::state},
    {"HYPVEL", D::speed, "orbit", "hyperbolic excess velocity, sqrt(2 ENERGY), NaN if elliptic", ComputedAt::state},
    {"TRUNMX", D::angle, "orbit", "maximum true anomaly for hyperbolic orbit, cos^-1(-1/e)", ComputedAt::state},
    {"DECASY", D::angle, "orbit", "declination of the outgoing asymptote (OpenPOST name)", ComputedAt::state},
    {"RTASC", D::angle, "orbit", "right ascension of the outgoing asymptote, from the ECI x axis", ComputedAt::state},
    {"LATP", D::angle, "orbit", "geocentric latitude of perigee (OpenPOST name)", ComputedAt::state},
    {"LONGP", D::angle, "orbit", "inertial longitude of perigee, from the ECI x axis (OpenPOST name)", ComputedAt::state},
    // range
    {"DPRNG1", D::length, "range", "dot-product downrange from the initial position over the mean radius", ComputedAt::state},
    // user integrals (POST's additional integrals, INTGV)
    {"INTG1", D::dimensionless, "integrals", "user integral 1: the time integral of INTGV(1), in its unit times s (OpenPOST name)", ComputedAt::state},
    {"INTG2", D::dimensionless, "integrals", "user integral 2: the time integral of INTGV(2), in its unit times s (OpenPOST name)", ComputedAt::state},
    {"INTG3", D::dimensionless, "integrals", "user integral 3: the time integral of INTGV(3), in its unit times s (OpenPOST name)", ComputedAt::state},
    {"INTG4", D::dimensionless, "integrals", "user integral 4: the time integral of INTGV(4), in its unit times s (OpenPOST name)", ComputedAt::state},
    {"INTG5", D::dimensionless, "integrals", "user integral 5: the time integral of INTGV(5), in its unit times s (OpenPOST name)", ComputedAt::state},
    {"INTG6", D::dimensionless, "integrals", "user integral 6: the time integral of INTGV(6), in its unit times s (OpenPOST name)", ComputedAt::state},
    {"INTG7", D::dimensionless, "integrals", "user integral 7: the time integral of INTGV(7), in its unit times s (OpenPOST name)", ComputedAt::state},
    {"INTG8", D::dimensionless, "integrals", "user integral 8: the time integral of INTGV(8), in its unit times s (OpenPOST name)", ComputedAt::state},
    {"INTG9", D::dimensionless, "integrals", "user integral 9: the time integral of INTGV(9), in its unit times s (OpenPOST name)", ComputedAt::state},
    {"INTG10", D::dimensionless, "integrals", "user integral 10: the time integral of INTGV(10), in its unit times s (OpenPOST name)", ComputedAt::state},
});

// The whole dictionary: the base rows above, then each vehicle model's own and the auxiliary
// calculations' (catalog/*.hpp).
inline constexpr auto kVariables =
    concat_arrays(kBaseVariables, kPropulsionVariables, kSteeringVariables, kFrameVariables, kHeatingVariables,
                  kTrimVariables, kAuxiliaryVariables);

// Other spellings of a name: POST's own symbol where DECK.md's binding vocabulary differs.
struct VariableAlias {
  std::string_view alias;
  std::string_view name;
};
inline constexpr std::array kVariableAliases = std::to_array<VariableAlias>({
    {"ATEM", "TEMP"},
    {"WPRP", "WPROP"},
    {"DV", "DVIMP"},
});
}  // namespace openpost::catalog
