#pragma once
// Everything a flight needs, typed and validated (STYLE.md P2): the initial state, the events as
// the schedule watches them, every phase the events can start, and what each event does to the
// vehicle. A deck is turned into these by scenario::flight_settings, which checks every deck
// error there; C++ code (the Python API, dispersions, tests) may build or change them directly.
// sim::fly takes nothing else: the simulation reads no deck.
//
// Phases and transitions (POST's carry-over rule, DECK.md section 2): the phase an event starts
// depends on the phase in force when it occurs (a secondary or roving event changes only the
// inputs its group sets). So the settings hold a graph: `phases` are the distinct phases that can
// be in force, and `transitions` say, for each phase in force and each event that can occur in
// it, which phase that event starts and what it does to the vehicle.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "openpost/auxiliary/range.hpp"
#include "openpost/core/diagnostic.hpp"
#include "openpost/core/units.hpp"
#include "openpost/core/variables.hpp"
#include "openpost/dynamics/flight_model.hpp"
#include "openpost/dynamics/impulse.hpp"
#include "openpost/events/event_spec.hpp"
#include "openpost/integrators/adams.hpp"
#include "openpost/vehicle/coefficient_sum.hpp"

namespace openpost::sim {

// INTEG (and ENCKEM): docs/integrators.md says when to use which.
enum class IntegratorKind { rk4, rk8, adams, laplace, encke_rk4, encke_rk8 };

// Where rate steering's quaternion starts (Eqs. V-42 to V-44).
enum class QuaternionStart {
  none,         // angular steering: the quaternion is not used
  current,      // the attitude at the event (event 1: the launch frame's axes)
  inertial,     // the inertial Euler angles ROLPC(1), YAWPC(1), PITPC(1) of the event's group
  aerodynamic,  // the aerodynamic angles ALPHA (or ALPPC(1)), BETA, BNKANG of the event's group
};

// What the phase's steering takes from the state when it starts.
struct SteeringStart {
  std::array<bool, 3> carried{};  // channel's constant term (c0, or c1 of Eq. V-64/V-65) is carried
  QuaternionStart quaternion = QuaternionStart::none;
  std::array<double, 3> initial_angles{};  // for QuaternionStart::inertial and ::aerodynamic (rad)
};

// One phase: its models (the equations of motion's FlightModel; the flight fills in what only the
// state gives: the phase's start time, the range origin, the carried steering terms), its
// integrator and step, its print list, and its pseudo-abort limits.
struct PhaseSettings {
  double event_number = 1.0;  // the event that starts it (for messages)
  dynamics::FlightModel model;
  IntegratorKind integrator = IntegratorKind::rk4;
  double step_s = 1.0;
  std::optional<double> true_anomaly_step_rad;  // DTRUAN: each step advances the true anomaly by it (VI-35)
  integrators::AdamsTolerances adams_tolerances;  // RELTOL, ABSTOL
  std::vector<VariableId> print_variables;
  double print_interval_s = 0.0;  // 0: events only
  std::optional<double> max_time_s;       // MAXTIM
  std::optional<double> max_altitude_m;   // ALTMAX
  std::optional<double> min_altitude_m;   // ALTMIN
  std::vector<std::size_t> integrals_restarted;  // user integrals set to 0 after the phase's event
  SteeringStart steering_start;  // what the steering takes from the state at the event
};

// The propellant a jettison at an event also drops (JETPRP).
enum class PropellantJettison {
  none,
  now,       // what remains at the event
  at_event,  // what remained at the earlier event `propellant_event` (JETPEV)
};

// The mass changes of an event (manual Eqs. V-1 to V-5), applied before its phase is flown:
//   - a new stage (the group sets WGTSG or WPLD): W+ = W_stg + W_pld                  (Eq. V-1)
//   - otherwise W+ = W- - W_jett - W_PR                                             (Eq. V-2)
//     with W_jett = `jettison_N`, or W_P (1/lambda - 1) from `mass_fraction`         (Eq. V-5)
//     (W_P the propellant loaded in the phase before), W_PR as `propellant_jettison` says;
//   - the propellant consumed W_PC restarts at `consumed_start_N` when set (WPC0, or 0 where WPROPI
//     loads a stage), else it carries across the event, propellant jettisoned counting as gone.
struct MassEvent {
  std::optional<double> new_stage_weight_N;
  double jettison_N = 0.0;
  std::optional<vehicle::CoefficientSum> mass_fraction;  // MFRACT's table, of the variables at the event
  std::string mass_fraction_table;                       // its name, for messages
  double propellant_loaded_before_N = 0.0;
  PropellantJettison propellant_jettison = PropellantJettison::none;
  double propellant_event = 0.0;  // JETPEV
  std::optional<double> consumed_start_N;
};

// One event of the schedule: how it is watched, and the impulse it fires (Eqs. VI-15 to VI-17,
// along the thrust direction of the phase it starts).
struct EventSettings {
  events::EventSpec spec;  // number, kind, criterion, values, tolerance, direction, source
  std::optional<dynamics::ImpulseSpec> impulse;
};

// What event `event` does when it occurs in phase `from`: it starts phase `to`, after `mass`.
struct PhaseTransition {
  std::size_t from = 0;
  std::size_t event = 0;  // index into FlightSettings::events
  std::size_t to = 0;
  MassEvent mass;
};

// What kind of latitude the launch frame's is (LATLTP): x_L along the ellipsoid's normal at a
// geodetic latitude, or along the geocentric radius at a geocentric one (manual p. III-3).
enum class LaunchLatitude { geodetic, geocentric };

// The launch frame [IL] (Eq. III-2): at the latitude (of `latitude_kind`) and longitude of the
// initial position unless given (LATL, LONL), with azimuth AZL.
struct LaunchFrameSettings {
  LaunchLatitude latitude_kind = LaunchLatitude::geodetic;
  std::optional<double> latitude_rad;
  std::optional<double> longitude_rad;
  double azimuth_rad = 0.0;
};

struct FlightSettings {
  UnitSystem units = UnitSystem::metric;  // of the messages' values
  std::vector<double> initial_state;      // x at t = 0 (dynamics/state_layout.hpp)
  LaunchFrameSettings launch_frame;
  auxiliary::RangeReferenceSettings range_reference;
  std::vector<EventSettings> events;  // in number order; events[0] is the initial event
  double final_event_number = 0.0;    // FESN
  std::vector<PhaseSettings> phases;  // phases[0] is in force from the initial event
  std::vector<PhaseTransition> transitions;  // sorted by (from, event), each pair once
  // The peak variables (MAX(V), TMIN(V,E), ...) anything reads: the flight tracks them from the
  // first event on (deck_variables.hpp).
  std::vector<VariableId> peaks;

  // The transition of `event` occurring in phase `from`; null when the settings have none (a
  // flight that reaches one stops with SIM_NO_TRANSITION).
  [[nodiscard]] const PhaseTransition* transition(std::size_t from, std::size_t event) const;
  // Adds (or replaces) a transition, keeping `transitions` sorted.
  void set_transition(PhaseTransition transition);
  // Whether `other` has the same events, phases and transitions (values aside): a checkpoint of a
  // flight with one may be resumed with the other.
  [[nodiscard]] bool same_structure(const FlightSettings& other) const;
};

}  // namespace openpost::sim
