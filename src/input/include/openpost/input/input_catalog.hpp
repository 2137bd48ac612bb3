#pragma once
// The rows of the deck schema: every input a deck may set, declared once (DECK.md sections 2-4).
// Ranges are in SI. The problem, environment and output rows are here; each vehicle model declares
// its own in catalog/<topic>_inputs.hpp, and kInputs joins them.

#include <array>
#include <string_view>

#include "openpost/core/array_concat.hpp"
#include "openpost/core/variables.hpp"
#include "openpost/input/catalog/auxiliary_inputs.hpp"
#include "openpost/input/catalog/catalog_common.hpp"
#include "openpost/input/catalog/dispersion_inputs.hpp"
#include "openpost/input/catalog/heating_inputs.hpp"
#include "openpost/input/catalog/propulsion_inputs.hpp"
#include "openpost/input/catalog/steering_inputs.hpp"
#include "openpost/input/catalog/trim_inputs.hpp"
#include "openpost/input/input_spec.hpp"

namespace openpost::input::catalog {


inline constexpr std::array<std::string_view, 4> kEventTypes = {"PRIMARY", "SECONDARY", "ROVING", "REPEATING"};
inline constexpr std::array<std::string_view, 2> kUnitSystems = {"METRIC", "ENGLISH"};
inline constexpr std::array<std::string_view, 4> kPlanets = {"FISHER1960", "SMITHSONIAN", "WGS84", "SPHERE"};
inline constexpr std::array<std::string_view, 3> kGravityModels = {"POINT", "J2", "J4"};
inline constexpr std::array<std::string_view, 6> kAtmospheres = {"NONE", "US1962", "US1976", "PATRICK1963",
                                                                 "EXPONENTIAL", "TABLE"};
inline constexpr std::array<std::string_view, 2> kUs1962Forms = {"POST", "STANDARD"};
inline constexpr std::array<std::string_view, 2> kUs1976Constants = {"SI", "ENGLISH"};
inline constexpr std::array<std::string_view, 2> kAtmosphereOutside = {"CLAMP", "ERROR"};
inline constexpr std::array<std::string_view, 3> kAeroForms = {"NONE", "LIFTDRAG", "AXIALNORMAL"};
inline constexpr std::array<std::string_view, 5> kIntegrators = {"RK4", "RK8", "ADAMS", "LAPLACE", "ENCKE"};
inline constexpr std::array<std::string_view, 2> kEnckeMethods = {"RK4", "RK8"};
inline constexpr std::array<std::string_view, 3> kCrossingDirections = {"EITHER", "INCREASING", "DECREASING"};
inline constexpr std::array<std::string_view, 3> kHoldDownOptions = {"NONE", "VERTICAL", "HORIZONTAL"};
inline constexpr std::array<std::string_view, 2> kIntegralSpans = {"FLIGHT", "PHASE"};
inline constexpr std::array<std::string_view, 6> kSearchMethods = {"PGA", "TARGET", "STEEPEST", "CONJGRAD",
                                                                   "DAVIDON", "SLSQP"};
inline constexpr std::array<std::string_view, 2> kOptimizationSenses = {"MAX", "MIN"};
inline constexpr std::array<std::string_view, 2> kDifferenceSchemes = {"FORWARD", "CENTRAL"};
inline constexpr std::array<std::string_view, 4> kInterpolations = {"LINEAR", "CUBIC", "SPLINE", "AKIMA"};
inline constexpr std::array<std::string_view, 3> kOutsidePolicies = {"ERROR", "CLAMP", "EXTRAPOLATE"};

inline constexpr std::size_t kMaxAeroTables = 8;       // POST: each coefficient sums up to 8 tables (V-15)
inline constexpr std::size_t kMaxPrintVariables = 200;
inline constexpr std::size_t kMaxRepeatValues = 100;
inline constexpr std::size_t kMaxUserIntegrals = kUserIntegralCount;  // the INTG1 .. INTG10 output variables
// INDVR and DEPVR with their companions (U, PERT, DEPVAL, ...): lists as long as the deck's problem,
// stored as given (a deck's arrays take only the elements it sets). The cap is far beyond a
// search's reach: each iteration flies a perturbed trajectory per variable, and the Jacobian holds
// variables x constraints doubles (800 MB at 10 000 x 10 000).
inline constexpr std::size_t kMaxSearchVariables = 10'000;
inline constexpr std::size_t kMaxBreakpoints = 100000;
inline constexpr std::size_t kMaxTableValues = 1000000;  // 100 x 100 x 100; F(10000000) took 474 MB
inline constexpr double kMaxRepetitions = 100000;        // REPNUM: each occurrence is an event of the summary

inline constexpr auto kBaseInputs = std::to_array<InputSpec>({
    // ---- $GENDAT: the event ------------------------------------------------------------------
    real_input("EVENT").at(S::event).about("event", "event number (real, increasing); the first $GENDAT is event 1 unless it says otherwise"),
    typed_input("EVTYPE", V::choice).one_of(kEventTypes).at(S::event).defaults("'PRIMARY'")
        .about("event", "kind of event: primary (in order), secondary, roving or repeating"),
    typed_input("CRITR", V::variable).at(S::event).about("event", "the variable whose value triggers the event"),
    real_input("VALUE").dimension_of("CRITR").at(S::event).about("event", "the value of CRITR at which the event occurs"),
    real_input("CRTOL").dimension_of("CRITR").above(0.0).at(S::event)
        .about("event", "tolerance on the criterion (default chosen per variable)"),
    typed_input("CRDIR", V::choice).one_of(kCrossingDirections).at(S::event).defaults("'EITHER'")
        .about("event", "direction in which CRITR must pass VALUE: either, increasing or decreasing (OpenPOST input)"),
    real_input("REPINC").dimension_of("CRITR").at(S::event)
        .about("event", "repeating event: increment of VALUE between occurrences"),
    typed_input("REPNUM", V::integer).within(1.0, kMaxRepetitions).at(S::event)
        .about("event", "repeating event: number of occurrences, at most 100 000"),
    real_input("REPVAL").dimension_of("CRITR").array(kMaxRepeatValues).at(S::event)
        .about("event", "repeating event: the list of criterion values, instead of REPINC/REPNUM"),
    // ---- $GENDAT: problem set-up (first event) ----------------------------------------------
    typed_input("UNITS", V::choice).one_of(kUnitSystems).at(S::first_event).defaults("'METRIC'")
        .about("problem", "unit system of the deck and its outputs (angles are degrees in both)"),
    real_input("FESN").at(S::first_event).about("problem", "final event number: the problem ends when this event occurs"),
    real_input("MAXTIM", D::time).above(0.0).about("problem", "abort when TIME exceeds this"),
    real_input("ALTMAX", D::length).about("problem", "abort when ALTITO exceeds this"),
    real_input("ALTMIN", D::length).about("problem", "abort when ALTITO falls below this"),
    typed_input("HOLDDN", V::choice).one_of(kHoldDownOptions).defaults("'NONE'")
        .about("problem", "launch hold-down: none, vertical take-off (Eq. VI-36) or horizontal take-off (Eqs. VI-37, VI-38)"),
    typed_input("INTGV", V::variable).array(kMaxUserIntegrals).at(S::first_event)
        .about("problem", "user integrals: INTG<i> is the time integral of variable INTGV(i) (POST's additional integrals)"),
    typed_input("INTGSP", V::choice).one_of(kIntegralSpans).array(kMaxUserIntegrals).at(S::first_event).defaults("'FLIGHT'")
        .about("problem", "span of user integral i: over the whole FLIGHT, or reset to 0 at every event (PHASE)"),
    // ---- $GENDAT: initial position (one option) -----------------------------------------------
    real_input("XI", D::length).at(S::first_event).about("initial position", "inertial position, X component"),
    real_input("YI", D::length).at(S::first_event).about("initial position", "inertial position, Y component"),
    real_input("ZI", D::length).at(S::first_event).about("initial position", "inertial position, Z component"),
    real_input("GDLAT", D::angle).within(-90.0 * kDeg, 90.0 * kDeg).at(S::first_event)
        .about("initial position", "geodetic latitude"),
    real_input("GCLAT", D::angle).within(-90.0 * kDeg, 90.0 * kDeg).at(S::first_event)
        .about("initial position", "geocentric latitude"),
    real_input("LONG", D::angle).at(S::first_event).about("initial position", "planet-relative longitude, positive East"),
    real_input("LONGI", D::angle).at(S::first_event).about("initial position", "inertial longitude"),
    real_input("ALTITO", D::length).at(S::first_event).about("initial position", "altitude above the oblate surface"),
    real_input("GCRAD", D::length).above(0.0).at(S::first_event).about("initial position", "geocentric radius"),
    // ---- $GENDAT: initial velocity (one option) -----------------------------------------------
    real_input("VXI", D::speed).at(S::first_event).about("initial velocity", "inertial velocity, X component"),
    real_input("VYI", D::speed).at(S::first_event).about("initial velocity", "inertial velocity, Y component"),
    real_input("VZI", D::speed).at(S::first_event).about("initial velocity", "inertial velocity, Z component"),
    real_input("VELI", D::speed).at_least(0.0).at(S::first_event).about("initial velocity", "inertial speed"),
    real_input("GAMMAI", D::angle).within(-90.0 * kDeg, 90.0 * kDeg).at(S::first_event).defaults("0.0")
        .about("initial velocity", "inertial flight-path angle"),
    real_input("AZVELI", D::angle).at(S::first_event).defaults("0.0")
        .about("initial velocity", "inertial velocity azimuth, clockwise from North"),
    real_input("VELR", D::speed).at_least(0.0).at(S::first_event).about("initial velocity", "planet-relative speed"),
    real_input("GAMMAR", D::angle).within(-90.0 * kDeg, 90.0 * kDeg).at(S::first_event).defaults("0.0")
        .about("initial velocity", "planet-relative flight-path angle"),
    real_input("AZVELR", D::angle).at(S::first_event).defaults("0.0")
        .about("initial velocity", "planet-relative velocity azimuth, clockwise from North"),
    real_input("VELA", D::speed).at_least(0.0).at(S::first_event).about("initial velocity", "atmosphere-relative speed"),
    real_input("GAMMAA", D::angle).within(-90.0 * kDeg, 90.0 * kDeg).at(S::first_event).defaults("0.0")
        .about("initial velocity", "atmosphere-relative flight-path angle"),
    real_input("AZVELA", D::angle).at(S::first_event).defaults("0.0")
        .about("initial velocity", "atmosphere-relative velocity azimuth, clockwise from North"),
    real_input("ALTP", D::length).at(S::first_event).about("initial velocity", "orbit: perigee altitude above the surface radius below the perigee (Eq. VI-12)"),
    real_input("ALTA", D::length).at(S::first_event).about("initial velocity", "orbit: apogee altitude above the surface radius below the perigee (Eq. VI-12)"),
    real_input("INC", D::angle).within(0.0, 180.0 * kDeg).at(S::first_event).about("initial velocity", "orbit: inclination"),
    real_input("LAN", D::angle).at(S::first_event).defaults("0.0").about("initial velocity", "orbit: longitude of the ascending node"),
    real_input("ARGP", D::angle).at(S::first_event).defaults("0.0").about("initial velocity", "orbit: argument of perigee"),
    real_input("TRUAN", D::angle).at(S::first_event).defaults("0.0").about("initial velocity", "orbit: true anomaly"),
    // ---- $GENDAT: planet ----------------------------------------------------------------------
    typed_input("PLANET", V::choice).one_of(kPlanets).defaults("'FISHER1960'")
        .about("planet", "planet model: constants of the 1960 Fisher Earth (POST's default), Smithsonian, WGS-84, or a sphere"),
    real_input("RE", D::length).above(0.0).about("planet", "equatorial radius (overrides PLANET)"),
    real_input("RP", D::length).above(0.0).about("planet", "polar radius (overrides PLANET)"),
    real_input("OMEGA", D::angular_rate).about("planet", "rotation rate (overrides PLANET)"),
    real_input("MU", D::gravitational_parameter).above(0.0).about("planet", "gravitational parameter (overrides PLANET)"),
    real_input("J2").about("planet", "second zonal harmonic (overrides PLANET)"),
    real_input("J3").about("planet", "third zonal harmonic (overrides PLANET)"),
    real_input("J4").about("planet", "fourth zonal harmonic (overrides PLANET)"),
    typed_input("GRAV", V::choice).one_of(kGravityModels).defaults("'J2'")
        .about("planet", "gravity model: point mass, J2, or zonal harmonics J2 to J4"),
    // ---- $GENDAT: atmosphere and winds -------------------------------------------------------
    typed_input("ATMOS", V::choice).one_of(kAtmospheres).defaults("'US1962'")
        .about("atmosphere", "atmosphere model"),
    typed_input("ATM62", V::choice).one_of(kUs1962Forms).defaults("'POST'")
        .about("atmosphere", "US1962: POST's form (Table IV-1 above 90 km, Eq. IV-6 with R = (RE + RP)/2 of the planet), or the 1962 standard's own (r0 = 6356.766 km)"),
    typed_input("ATM76", V::choice).one_of(kUs1976Constants).defaults("'SI'")
        .about("atmosphere", "US1976 sea-level constants: the SI definition, or the English tables' rounded P0, rho0, g0"),
    typed_input("ATMOUT", V::choice).one_of(kAtmosphereOutside).defaults("'CLAMP'")
        .about("atmosphere", "below the floor of US1962, US1976 (-5 km) or PATRICK1963 (0 km): hold the floor's values (counted), or stop with an error"),
    real_input("RHO0", D::density).above(0.0).defaults("1.225")
        .about("atmosphere", "EXPONENTIAL: density at HREF"),
    real_input("HSCALE", D::length).above(0.0).defaults("7200.0").about("atmosphere", "EXPONENTIAL: scale height"),
    real_input("HREF", D::length).defaults("0.0").about("atmosphere", "EXPONENTIAL: reference altitude of RHO0"),
    real_input("TISO", D::temperature).above(0.0)
        .about("atmosphere", "EXPONENTIAL: isothermal temperature (default: the one in hydrostatic balance with HSCALE)"),
    real_input("CSISO", D::speed).above(0.0)
        .about("atmosphere", "EXPONENTIAL: speed of sound (default: from TISO by the gas law)"),
    typed_input("PREST", V::table_name).of(D::pressure).about("atmosphere", "TABLE: pressure versus ALTITO"),
    typed_input("TEMPT", V::table_name).of(D::temperature).about("atmosphere", "TABLE: temperature versus ALTITO"),
    typed_input("DENST", V::table_name).of(D::density)
        .about("atmosphere", "TABLE: density versus ALTITO (default: from the gas law)"),
    typed_input("CST", V::table_name).of(D::speed)
        .about("atmosphere", "TABLE: speed of sound versus ALTITO (default: from the gas law)"),
    real_input("GAMATM").above(1.0).defaults("1.4").about("atmosphere", "TABLE, EXPONENTIAL: ratio of specific heats"),
    real_input("MOLWT").above(0.0).defaults("28.9644")
        .about("atmosphere", "TABLE, EXPONENTIAL: molecular weight, kg/kmol"),
    typed_input("WINDN", V::table_name).of(D::speed).about("atmosphere", "wind, North component table"),
    typed_input("WINDE", V::table_name).of(D::speed).about("atmosphere", "wind, East component table"),
    typed_input("WINDD", V::table_name).of(D::speed).about("atmosphere", "wind, down component table (an updraft is negative)"),
    typed_input("WINDS", V::table_name).of(D::speed).about("atmosphere", "wind speed table (with WINDAZ)"),
    typed_input("WINDAZ", V::table_name).of(D::angle).about("atmosphere", "wind azimuth table, clockwise from North (with WINDS)"),
    real_input("WINDAB", D::angle).defaults("180.0")
        .about("atmosphere", "wind azimuth bias: 180 for meteorological data (wind FROM the azimuth), 0 for vectors (TOWARD)"),
    real_input("ATMSCL").above(0.0).defaults("1.0")
        .about("atmosphere", "density scale factor: multiplies the density of every model, so DENS, DYNP, REYNO, the aerodynamic forces and the heating rates (not the pressure, temperature or speed of sound) (OpenPOST input)"),
    real_input("WNDSCL").above(0.0).defaults("1.0")
        .about("atmosphere", "wind scale factor: multiplies the wind vector of the wind tables, every component (OpenPOST input)"),
    // ---- $GENDAT: vehicle ---------------------------------------------------------------------
    real_input("WGTSG", D::force).above(0.0).about("vehicle", "stage weight (mass x g0)"),
    real_input("WPLD", D::force).at_least(0.0).defaults("0.0").about("vehicle", "payload weight"),
    real_input("SREF", D::area).at_least(0.0).defaults("0.0").about("vehicle", "aerodynamic reference area"),
    real_input("LREF", D::length).at_least(0.0).defaults("0.0").about("vehicle", "aerodynamic reference length"),
    typed_input("AERO", V::choice).one_of(kAeroForms).defaults("'NONE'")
        .about("vehicle", "aerodynamic coefficients: none, lift/drag/side, or axial/normal/side"),
    typed_input("CDT", V::table_name).of(D::dimensionless).array(kMaxAeroTables).about("vehicle", "drag coefficient tables (summed)"),
    typed_input("CLT", V::table_name).of(D::dimensionless).array(kMaxAeroTables).about("vehicle", "lift coefficient tables (summed)"),
    typed_input("CYT", V::table_name).of(D::dimensionless).array(kMaxAeroTables).about("vehicle", "side-force coefficient tables (summed)"),
    typed_input("CAT", V::table_name).of(D::dimensionless).array(kMaxAeroTables).about("vehicle", "axial-force coefficient tables (summed)"),
    typed_input("CNT", V::table_name).of(D::dimensionless).array(kMaxAeroTables).about("vehicle", "normal-force coefficient tables (summed)"),
    real_input("CDSCL").above(0.0).defaults("1.0")
        .about("vehicle", "AERO = 'LIFTDRAG': scale factor multiplying C_D, the sum of the CDT tables (Eqs. V-15, V-16) (OpenPOST input)"),
    real_input("CLSCL").above(0.0).defaults("1.0")
        .about("vehicle", "AERO = 'LIFTDRAG': scale factor multiplying C_L, the sum of the CLT tables (Eqs. V-15, V-16) (OpenPOST input)"),
    real_input("CASCL").above(0.0).defaults("1.0")
        .about("vehicle", "AERO = 'AXIALNORMAL': scale factor multiplying C_A, the sum of the CAT tables (Eqs. V-15, V-16) (OpenPOST input)"),
    real_input("CNSCL").above(0.0).defaults("1.0")
        .about("vehicle", "AERO = 'AXIALNORMAL': scale factor multiplying C_N, the sum of the CNT tables (Eqs. V-15, V-16) (OpenPOST input)"),
    real_input("CYSCL").above(0.0).defaults("1.0")
        .about("vehicle", "scale factor multiplying C_Y, the sum of the CYT tables, in either form (OpenPOST input)"),
    real_input("ALPHA", D::angle).defaults("0.0").about("attitude", "angle of attack (constant in the phase)"),
    real_input("BETA", D::angle).defaults("0.0").about("attitude", "sideslip angle (constant in the phase)"),
    real_input("BNKANG", D::angle).defaults("0.0").about("attitude", "bank angle (constant in the phase)"),
    real_input("ALPHAI", D::angle).defaults("0.0").about("attitude", "STEER = 'AEROI': inertial angle of attack, about the inertial velocity (constant in the phase; the ALP channel's c0)"),
    real_input("BETAI", D::angle).defaults("0.0").about("attitude", "STEER = 'AEROI': inertial sideslip angle (constant in the phase; the BET channel's c0)"),
    real_input("BNKANI", D::angle).defaults("0.0").about("attitude", "STEER = 'AEROI': inertial bank angle (constant in the phase; the BNK channel's c0)"),
    // ---- $GENDAT: integration and output ------------------------------------------------------
    typed_input("INTEG", V::choice).one_of(kIntegrators).defaults("'RK4'")
        .about("integration", "integrator: Runge-Kutta 4, Shanks 8th order (12 stages), variable-step variable-order Adams (CVODE), Laplace's two-body f and g (Eqs. VI-27 to VI-31) or Encke's method (VI-32 to VI-34); docs/integrators.md"),
    real_input("DT", D::time).at_least(1e-6).defaults("1.0")
        .about("integration", "integration step, at least 1 us (a smaller one spends the 20 million steps of a phase in 20 s of flight); for ADAMS the interval at which its steps are checked for events and prints (its own steps vary)"),
    real_input("DTRUAN", D::angle).at_least(1e-6).at_most(180.0 * kDeg)
        .about("integration", "integration step as an increment of true anomaly instead of DT (Eq. VI-35); the conic must be closed or the increment reachable (OpenPOST input)"),
    typed_input("ENCKEM", V::choice).one_of(kEnckeMethods).defaults("'RK4'")
        .about("integration", "INTEG = 'ENCKE': the Runge-Kutta method that integrates the deviation from the osculating conic, rectified every step (not Adams: docs/integrators.md, section 8.3) (OpenPOST input)"),
    real_input("RELTOL").above(0.0).defaults("1.0E-10")
        .about("integration", "INTEG = 'ADAMS': relative error tolerance of each step (OpenPOST input)"),
    real_input("ABSTOL").above(0.0).defaults("1.0E-6")
        .about("integration", "INTEG = 'ADAMS': absolute error tolerance of each step, in SI units of every state component (m, m/s, kg, ...) (OpenPOST input)"),
    typed_input("PRNT", V::variable).array(kMaxPrintVariables).about("output", "print list: the variables of trajectory.csv"),
    real_input("PRNC", D::time).at_least(1e-6).or_zero().defaults("0.0")
        .about("output", "print interval, 0 (events only) or at least 1 us (a smaller one fills the 10 million rows of a run in 10 s of flight); events are always printed"),
    // ---- $SEARCH -------------------------------------------------------------------------------
    typed_input("SRCHM", V::choice).in(G::search).at(S::group).one_of(kSearchMethods).defaults("'PGA'")
        .about("search", "method: projected gradient, targeting only, penalty methods, or a backend"),
    typed_input("MAXITR", V::integer).in(G::search).at(S::group).at_least(1.0).defaults("20")
        .about("search", "maximum iterations, for every method (SLSQP: the points its line searches accept)"),
    typed_input("MAXEVL", V::integer).in(G::search).at(S::group).at_least(1.0)
        .about("search", "SLSQP: maximum trial points evaluated, line-search trials included (perturbed trajectories not counted; default: none, MAXITR bounds the search; OpenPOST name)"),
    typed_input("OPT", V::choice).in(G::search).at(S::group).one_of(kOptimizationSenses).defaults("'MIN'")
        .about("search", "maximize or minimize OPTVAR"),
    typed_input("OPTVAR", V::variable).in(G::search).at(S::group).about("search", "the variable to optimize"),
    real_input("OPTPH").in(G::search).at(S::group).about("search", "the event at which OPTVAR is taken"),
    real_input("WOPT").in(G::search).at(S::group).above(0.0).defaults("1.0").about("search", "cost scale factor"),
    real_input("COSTTL").in(G::search).at(S::group).above(0.0).defaults("1.0E-6")
        .about("search", "convergence: change of the weighted cost over an iteration (Eq. VIII-75; OpenPOST name)"),
    real_input("INDVTL").in(G::search).at(S::group).above(0.0).defaults("1.0E-5")
        .about("search", "convergence: length of an iteration's step in the scaled independent variables (Eq. VIII-75; OpenPOST name)"),
    real_input("OPTSTP").in(G::search).at(S::group).above(0.0).defaults("0.1")
        .about("search", "length of a first optimization trial, scaled variables (0.1: 10 % under percentage scaling; OpenPOST name)"),
    real_input("PENWT").in(G::search).at(S::group).above(0.0).defaults("1.0")
        .about("search", "first penalty weight W of P2 = P + W e'e, raised until the constraints are met, STEEPEST, CONJGRAD, DAVIDON (Eq. VIII-50; OpenPOST name)"),
    typed_input("DIFFS", V::choice).in(G::search).at(S::group).one_of(kDifferenceSchemes).defaults("'FORWARD'")
        .about("search", "sensitivities by forward or central differences (OpenPOST name)"),
    typed_input("INDVR", V::search_variable).in(G::search).at(S::group).array(kMaxSearchVariables)
        .about("search", "independent variables: $GENDAT inputs, possibly indexed ('PITPC(2)'), or a table's value F(k) or F(i,j,..) or its MULT: 'CD_MACH.F(3)', 'THRUST.F(2,4)', 'CD_MACH.MULT' (Eq. V-63; docs/optimize.md)"),
    real_input("INDPH").in(G::search).at(S::group).array(kMaxSearchVariables)
        .about("search", "the event whose input INDVR(i) is (none for a table's value: a table is the same at every event)"),
    real_input("U").in(G::search).at(S::group).dimension_of("INDVR").array(kMaxSearchVariables)
        .about("search", "starting value of INDVR(i) (default: the deck's value)"),
    real_input("PERT").in(G::search).at(S::group).dimension_of("INDVR").array(kMaxSearchVariables)
        .about("search", "finite-difference perturbation of INDVR(i)"),
    real_input("UMIN").in(G::search).at(S::group).dimension_of("INDVR").array(kMaxSearchVariables)
        .about("search", "lower bound of INDVR(i) (OpenPOST name; none when not given)"),
    real_input("UMAX").in(G::search).at(S::group).dimension_of("INDVR").array(kMaxSearchVariables)
        .about("search", "upper bound of INDVR(i) (OpenPOST name; none when not given)"),
    real_input("USCALE").in(G::search).at(S::group).dimension_of("INDVR").above(0.0).array(kMaxSearchVariables)
        .about("search", "scale of INDVR(i): the change that counts as one in the scaled variables (OpenPOST name; default |U(i)|, percentage scaling, or 1 where U(i) = 0)"),
    typed_input("DEPVR", V::variable).in(G::search).at(S::group).array(kMaxSearchVariables)
        .about("search", "constraint variables"),
    real_input("DEPPH").in(G::search).at(S::group).array(kMaxSearchVariables)
        .about("search", "the event at which DEPVR(j) is taken"),
    real_input("DEPVAL").in(G::search).at(S::group).dimension_of("DEPVR").array(kMaxSearchVariables)
        .about("search", "target value of DEPVR(j)"),
    real_input("DEPTL").in(G::search).at(S::group).dimension_of("DEPVR").above(0.0).array(kMaxSearchVariables)
        .about("search", "tolerance on DEPVR(j)"),
    typed_input("IDEPVR", V::integer).in(G::search).at(S::group).within(-1.0, 1.0).array(kMaxSearchVariables)
        .defaults("0").about("search", "constraint type: 0 equality, 1 DEPVR >= DEPVAL, -1 DEPVR <= DEPVAL"),
    typed_input("INDSEG", V::integer).in(G::search).at(S::group).at_least(0.0).array(kMaxSearchVariables)
        .defaults("0").about("search", "decomposition (Appendix A): the segment whose subproblem control INDVR(i) is; 0 a master-problem control (OpenPOST name)"),
    typed_input("DEPSEG", V::integer).in(G::search).at(S::group).at_least(0.0).array(kMaxSearchVariables)
        .defaults("0").about("search", "decomposition: the segment whose subproblem constraint DEPVR(j) is (an equality); 0 a master-problem constraint (OpenPOST name)"),
    typed_input("TGTVAR", V::integer).in(G::search).at(S::group).within(0.0, 1.0).array(kMaxSearchVariables)
        .defaults("0").about("search", "decomposition: 1 makes the target DEPVAL(j) of a segment constraint a master-problem variable, starting at DEPVAL(j) (OpenPOST name)"),
    real_input("JACFR").in(G::search).at(S::group).above(0.0).at_most(1.0).defaults("0.5")
        .about("search", "decomposition: a subproblem's Jacobian is kept while each Newton-Raphson step leaves at most this fraction of the error norm (Appendix A's p; OpenPOST name)"),
    typed_input("NRITR", V::integer).in(G::search).at(S::group).at_least(1.0).defaults("20")
        .about("search", "decomposition: Newton-Raphson iterations allowed a subproblem at each master point (OpenPOST name)"),
    // ---- $TABLE --------------------------------------------------------------------------------
    typed_input("NAME", V::text).in(G::table).at(S::group).about("table", "the table's name, by which inputs refer to it"),
    typed_input("ARGS", V::variable).in(G::table).at(S::group).array(3).about("table", "one to three argument variables"),
    real_input("X").in(G::table).at(S::group).dimension_of("ARGS", 1).array(kMaxBreakpoints)
        .about("table", "breakpoints of the first argument, strictly increasing"),
    real_input("Y").in(G::table).at(S::group).dimension_of("ARGS", 2).array(kMaxBreakpoints)
        .about("table", "breakpoints of the second argument, strictly increasing"),
    real_input("Z").in(G::table).at(S::group).dimension_of("ARGS", 3).array(kMaxBreakpoints)
        .about("table", "breakpoints of the third argument, strictly increasing"),
    real_input("F").in(G::table).at(S::group).array(kMaxTableValues)
        .about("table", "values, first argument varying fastest, in the units of the quantity the table gives"),
    typed_input("INTERP", V::choice).in(G::table).at(S::group).one_of(kInterpolations).defaults("'LINEAR'")
        .about("table", "interpolation along every argument: linear, 4-point Lagrange cubic, natural cubic spline, or Akima's 1970 spline (docs/tables.md)"),
    typed_input("OUTSIDE", V::choice).in(G::table).at(S::group).one_of(kOutsidePolicies).defaults("'CLAMP'")
        .about("table", "outside the breakpoints: stop with an error, hold the end value (counted), or extrapolate"),
    typed_input("MULT", V::real_or_variable).in(G::table).at(S::group).defaults("1.0")
        .about("table", "multiplier: a constant or a variable name"),
    // ---- $VARDEF (docs/variables.md, user variables) ------------------------------------------
    typed_input("NAME", V::text).in(G::vardef).at(S::group)
        .about("user variable", "the variable's name: a letter, then letters, digits or _; not a dictionary name"),
    typed_input("EXPR", V::text).in(G::vardef).at(S::group)
        .about("user variable", "its value: an expression of variables (in the deck's units), numbers, + - * / ^, ( ) and functions"),
    typed_input("UNIT", V::text).in(G::vardef).at(S::group)
        .about("user variable", "the unit the expression's value is in ('ft/s', 'deg', 'BTU/ft^2/s', ...); none: dimensionless"),
});

// Every input: the base rows above, then each vehicle model's own.
inline constexpr auto kInputs = concat_arrays(kBaseInputs, kPropulsionInputs, kSteeringInputs, kHeatingInputs, kTrimInputs,
                                              kAuxiliaryInputs, kDispersionInputs);

}  // namespace openpost::input::catalog
