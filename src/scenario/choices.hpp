#pragma once
// The choice inputs the phases and events read, each as the enum it stands for (input/choice.hpp):
// every choice of the catalog is mapped once, here, and the compiler checks that none is missing.

#include <array>

#include "openpost/dynamics/flight_model.hpp"
#include "openpost/events/event_spec.hpp"
#include "openpost/input/choice.hpp"
#include "openpost/sim/flight_settings.hpp"
#include "openpost/vehicle/aerodynamics.hpp"
#include "openpost/vehicle/trim.hpp"

namespace openpost::scenario::choices {

using input::Choice;
using input::maps_every_choice;

inline constexpr std::array kAeroForms{Choice{"NONE", vehicle::AeroForm::none},
                                       Choice{"LIFTDRAG", vehicle::AeroForm::lift_drag},
                                       Choice{"AXIALNORMAL", vehicle::AeroForm::axial_normal}};
static_assert(maps_every_choice("AERO", kAeroForms));

// ENCKE stands for Encke over RK4 until ENCKEM says which.
inline constexpr std::array kIntegrators{
    Choice{"RK4", sim::IntegratorKind::rk4}, Choice{"RK8", sim::IntegratorKind::rk8},
    Choice{"ADAMS", sim::IntegratorKind::adams}, Choice{"LAPLACE", sim::IntegratorKind::laplace},
    Choice{"ENCKE", sim::IntegratorKind::encke_rk4}};
static_assert(maps_every_choice("INTEG", kIntegrators));
inline constexpr std::array kEnckeMethods{Choice{"RK4", sim::IntegratorKind::encke_rk4},
                                          Choice{"RK8", sim::IntegratorKind::encke_rk8}};
static_assert(maps_every_choice("ENCKEM", kEnckeMethods));

inline constexpr std::array kHoldDowns{Choice{"NONE", dynamics::HoldDown::none},
                                       Choice{"VERTICAL", dynamics::HoldDown::vertical},
                                       Choice{"HORIZONTAL", dynamics::HoldDown::horizontal}};
static_assert(maps_every_choice("HOLDDN", kHoldDowns));

inline constexpr std::array kLossFrames{Choice{"INERTIAL", dynamics::VelocityLossFrame::inertial},
                                        Choice{"RELATIVE", dynamics::VelocityLossFrame::relative}};
static_assert(maps_every_choice("VLOSS", kLossFrames));

// INTGSP: whether a user integral runs over the flight or starts again at each phase.
enum class IntegralSpan { flight, phase };
inline constexpr std::array kIntegralSpans{Choice{"FLIGHT", IntegralSpan::flight}, Choice{"PHASE", IntegralSpan::phase}};
static_assert(maps_every_choice("INTGSP", kIntegralSpans));

// STEER: an angle set steered channel by channel, or the body rates.
enum class SteeringOption { aerodynamic, inertial, relative, rates, inertial_aerodynamic };
inline constexpr std::array kSteeringOptions{
    Choice{"AERO", SteeringOption::aerodynamic}, Choice{"INERTIAL", SteeringOption::inertial},
    Choice{"RELATIVE", SteeringOption::relative}, Choice{"RATES", SteeringOption::rates},
    Choice{"AEROI", SteeringOption::inertial_aerodynamic}};
static_assert(maps_every_choice("STEER", kSteeringOptions));

// LATLTP: the kind of latitude LATL is, the launch frame's x axis along the normal or the radius.
inline constexpr std::array kLaunchLatitudeKinds{Choice{"GEODETIC", sim::LaunchLatitude::geodetic},
                                                 Choice{"GEOCENTRIC", sim::LaunchLatitude::geocentric}};
static_assert(maps_every_choice("LATLTP", kLaunchLatitudeKinds));

// <channel>LAW: the law of one steering channel (Eqs. V-62 to V-65).
enum class ChannelLawKind { polynomial, table, linear, feedback };
inline constexpr std::array kChannelLaws{
    Choice{"POLY", ChannelLawKind::polynomial}, Choice{"TABLE", ChannelLawKind::table},
    Choice{"LINEAR", ChannelLawKind::linear}, Choice{"FEEDBACK", ChannelLawKind::feedback}};
static_assert(maps_every_choice("ALPLAW", kChannelLaws) && maps_every_choice("BETLAW", kChannelLaws) &&
              maps_every_choice("BNKLAW", kChannelLaws) && maps_every_choice("ROLLAW", kChannelLaws) &&
              maps_every_choice("YAWLAW", kChannelLaws) && maps_every_choice("PITLAW", kChannelLaws));

inline constexpr std::array kTrimPlanes{
    Choice{"NONE", vehicle::TrimPlanes::none}, Choice{"PITCH", vehicle::TrimPlanes::pitch},
    Choice{"YAW", vehicle::TrimPlanes::yaw}, Choice{"BOTH", vehicle::TrimPlanes::both}};
static_assert(maps_every_choice("TRIM", kTrimPlanes));
inline constexpr std::array kTrimModes{Choice{"ENGINES", vehicle::TrimMode::engines},
                                       Choice{"FLAPS", vehicle::TrimMode::flaps}};
static_assert(maps_every_choice("TRIMOD", kTrimModes));

inline constexpr std::array kPropellantJettison{Choice{"NONE", sim::PropellantJettison::none},
                                                Choice{"NOW", sim::PropellantJettison::now},
                                                Choice{"EVENT", sim::PropellantJettison::at_event}};
static_assert(maps_every_choice("JETPRP", kPropellantJettison));

inline constexpr std::array kCrossingDirections{Choice{"EITHER", events::CrossingDirection::either},
                                                Choice{"INCREASING", events::CrossingDirection::increasing},
                                                Choice{"DECREASING", events::CrossingDirection::decreasing}};
static_assert(maps_every_choice("CRDIR", kCrossingDirections));

}  // namespace openpost::scenario::choices
