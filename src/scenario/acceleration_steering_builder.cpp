#include "acceleration_steering_builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "openpost/input/schema.hpp"
#include "input_loc.hpp"
#include "openpost/sim/messages.hpp"
#include "openpost/sim/steering_messages.hpp"

namespace openpost::scenario {
namespace {

namespace messages = sim::messages;

using guidance::ControlKind;
using guidance::kMaxSteeringEquations;
using input::InputId;
using messages::number_text;

constexpr VariableId kThrottle = variable_id("ETA");
constexpr double kDefaultToleranceDeckUnits = 1e-6;

// What the force part of the derivative computes from the controls (force_stage.hpp): the
// forces, accelerations, propulsion, trim and attitude outputs; not gravity (before it), the body
// rates (after it), the steering's own residuals, nor what the last event added.
bool computed_from_forces(VariableId v) {
  const std::string_view category = variable_info(v).category;
  const std::string_view name = variable_info(v).name;
  for (std::string_view other : {"GXI", "GYI", "GZI", "GMAG", "ROLBD", "PITBD", "YAWBD", "GAITN", "DVIMP", "WPIMP"})
    if (name == other) return false;
  if (name.starts_with("GAERR")) return false;
  return category == "forces" || category == "propulsion" || category == "trim" || category == "attitude";
}

class Builder {
 public:
  Builder(const input::Deck& deck, const input::Phase& phase, Diagnostics& out)
      : deck_(deck), phase_(phase), inputs_(phase.inputs), out_(out) {}

  bool build(const std::optional<std::array<VariableId, 3>>& channels, dynamics::FlightModel& model) {
    if (!inputs_.logical_or_default(input::input_id("GASTR"))) {
      for (const InputId id : {input::input_id("GACTL"), input::input_id("GAVAR"), input::input_id("GAVAL"),
                               input::input_id("GATOL"), input::input_id("GAITER"), input::input_id("GAMIN"),
                               input::input_id("GAMAX")})
        unused_if_set(id, "generalized acceleration steering is off (GASTR = .FALSE.)");
      return ok_;
    }
    const std::size_t controls = leading(input::input_id("GACTL")), equations = leading(input::input_id("GAVAR"));
    if (controls == 0 || controls != equations) {
      report(make_diagnostic(messages::steering_not_square, event(), controls, equations),
             controls == 0 ? input::input_id("GASTR") : input::input_id("GACTL"));
      return false;
    }
    if (!channels) {
      report(make_diagnostic(messages::steering_input_unused, "GASTR", event(),
                             "generalized acceleration steering solves for steering angles, and STEER = 'RATES' "
                             "steers by body rates"),
             input::input_id("GASTR"));
      return false;
    }
    guidance::AccelerationSteering steering;
    steering.count = controls;
    steering.max_iterations = static_cast<std::size_t>(inputs_.integer_or_default(input::input_id("GAITER")));
    for (std::size_t j = 0; j < controls; ++j) {
      steering.controls[j] = control(j, *channels, model, steering);
      steering.equations[j] = equation(j);
    }
    if (ok_) model.acceleration_steering = steering;
    return ok_;
  }

 private:
  [[nodiscard]] std::string event() const { return number_text(phase_.event_number); }

  // At the input `at` names, else at the phase's group.
  void report(Diagnostic d, std::optional<InputId> at = std::nullopt) {
    d.loc = input_loc(inputs_, at, phase_.loc);
    out_.add(std::move(d));
    ok_ = false;
  }

  void unused_if_set(InputId id, std::string_view why) {
    if (phase_.own_inputs.find(id))
      report(make_diagnostic(messages::steering_input_unused, input::input_spec(id).name, event(), why), id);
  }

  // How many elements from 1 on are given (GACTL(1), GACTL(2), ...).
  [[nodiscard]] std::size_t leading(InputId id) const {
    std::size_t n = 0;
    while (n < kMaxSteeringEquations && inputs_.variable(id, n + 1)) ++n;
    return n;
  }

  guidance::SteeringControl control(std::size_t j, const std::array<VariableId, 3>& channels,
                                    const dynamics::FlightModel& model, const guidance::AccelerationSteering& so_far) {
    const VariableId v = *inputs_.variable(input::input_id("GACTL"), j + 1);
    guidance::SteeringControl c{.kind = ControlKind::channel, .channel = 0, .variable = v,
                                .lower = -std::numeric_limits<double>::infinity(),
                                .upper = std::numeric_limits<double>::infinity()};
    const auto invalid = [&](std::string_view why) {
      report(make_diagnostic(messages::steering_control_invalid, fmt::format("GACTL({})", j + 1),
                             variable_info(v).name, event(), why),
             input::input_id("GACTL"));
    };
    const auto* channel = std::find(channels.begin(), channels.end(), v);
    if (v == kThrottle) {
      c.kind = ControlKind::throttle;
      c.lower = 0.0;
      c.upper = 1.0;
      if (!model.propulsion.thrusting()) invalid("the throttle ETA needs an engine that is on (ENGON)");
    } else if (channel != channels.end()) {
      c.channel = static_cast<std::size_t>(channel - channels.begin());
    } else {
      invalid(fmt::format("the controls are the phase's steering angles, {}, {} and {} (STEER), and the throttle ETA",
                          variable_info(channels[0]).name, variable_info(channels[1]).name,
                          variable_info(channels[2]).name));
    }
    for (std::size_t k = 0; k < j; ++k)
      if (so_far.controls[k].variable == v) invalid(fmt::format("GACTL({}) is the same control", k + 1));
    if (const std::optional<double> lower = inputs_.real(input::input_id("GAMIN"), j + 1)) c.lower = *lower;
    if (const std::optional<double> upper = inputs_.real(input::input_id("GAMAX"), j + 1)) c.upper = *upper;
    if (!(c.lower < c.upper))
      invalid(fmt::format("its bounds GAMIN({0}) and GAMAX({0}) leave no room (lower {1}, upper {2})", j + 1,
                          quantity_text(c.lower, variable_info(v).dimension, deck_.units),
                          quantity_text(c.upper, variable_info(v).dimension, deck_.units)));
    return c;
  }

  guidance::SteeringEquation equation(std::size_t j) {
    const VariableId v = *inputs_.variable(input::input_id("GAVAR"), j + 1);
    if (!computed_from_forces(v))
      report(make_diagnostic(messages::steering_equation_invalid, fmt::format("GAVAR({})", j + 1),
                             variable_info(v).name, event()),
             input::input_id("GAVAR"));
    const std::optional<double> target = inputs_.real(input::input_id("GAVAL"), j + 1);
    if (!target)
      report(make_diagnostic(messages::steering_input_missing, fmt::format("equation {}", j + 1), event(),
                             "generalized acceleration steering (GASTR)",
                             fmt::format("GAVAL({0}), the value GAVAR({0}) is held at", j + 1)),
             input::input_id("GAVAR"));
    const double tolerance = inputs_.real(input::input_id("GATOL"), j + 1)
                                 .value_or(to_si(kDefaultToleranceDeckUnits, variable_info(v).dimension, deck_.units));
    return {.variable = v, .target = target.value_or(0.0), .tolerance = tolerance};
  }

  const input::Deck& deck_;
  const input::Phase& phase_;
  const input::InputSet& inputs_;
  Diagnostics& out_;
  bool ok_ = true;
};

}  // namespace

bool build_acceleration_steering(const input::Deck& deck, const input::Phase& phase,
                                 const std::optional<std::array<VariableId, 3>>& channel_variables,
                                 dynamics::FlightModel& model, Diagnostics& out) {
  return Builder(deck, phase, out).build(channel_variables, model);
}

}  // namespace openpost::scenario
