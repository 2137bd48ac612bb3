#include "steering_builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

#include "openpost/dynamics/equations_of_motion.hpp"
#include "input_loc.hpp"
#include "openpost/dynamics/state_layout.hpp"
#include "openpost/guidance/rate_kinematics.hpp"
#include "openpost/input/schema.hpp"
#include "openpost/math/frames.hpp"
#include "openpost/math/quaternion.hpp"
#include "openpost/planet/geodetic.hpp"
#include "openpost/sim/messages.hpp"
#include "openpost/sim/steering_messages.hpp"
#include "acceleration_steering_builder.hpp"
#include "choices.hpp"

namespace openpost::scenario {
namespace {

namespace messages = sim::messages;

using guidance::AngleSet;
using guidance::ChannelLaw;
using input::InputId;
using messages::number_text;

// The inputs of one steering channel (steering_inputs.hpp), by the channel's prefix.
// A channel's law inputs are <prefix><suffix>: ALPLAW, PITPC, ...
constexpr std::array<std::string_view, 11> kLawSuffixes{"LAW", "PC",  "PCV", "TAB", "PLE", "PLV",
                                                        "FBV", "FBR", "FBD", "KD",  "KR"};

// The inputs of rate steering alone.
constexpr std::array kRateSteeringInputs{
    input::input_id("RATOPT"),  input::input_id("WXPC"),    input::input_id("WYPC"),    input::input_id("WZPC"),
    input::input_id("WXPCV"),   input::input_id("WYPCV"),   input::input_id("WZPCV"),   input::input_id("ALPDPC"),
    input::input_id("ALPDPCV"), input::input_id("BETDPC"),  input::input_id("BETDPCV"), input::input_id("BNKDPC"),
    input::input_id("BNKDPCV"), input::input_id("YAWDPC"),  input::input_id("YAWDPCV"), input::input_id("PITDPC"),
    input::input_id("PITDPCV"), input::input_id("ROLDPC"),  input::input_id("ROLDPCV")};

struct Channel {
  // Views, not strings: clang 14 destroyed a string temporary it had not built in channels()'
  // initializer, beside its consteval input_id calls (the fuzz build crashed on every deck).
  Channel(std::string_view prefix_, std::string_view label_, std::optional<InputId> constant_)
      : prefix(prefix_), label(label_), constant(constant_) {
    for (std::size_t i = 0; i < kLawSuffixes.size(); ++i)
      law_inputs[i] = *input::find_input(input::GroupKind::gendat, prefix + std::string(kLawSuffixes[i]));
  }

  std::string prefix;  // ALP, BET, BNK, ROL, YAW, PIT
  std::string label;   // for messages
  std::optional<InputId> constant;  // ALPHA, BETA, BNKANG: the aerodynamic channels' c0 too
  std::array<InputId, kLawSuffixes.size()> law_inputs{};  // looked up once: phases are set up often

  // The input <prefix><suffix>; `suffix` is one of kLawSuffixes.
  [[nodiscard]] InputId id(std::string_view suffix) const {
    const auto* at = std::find(kLawSuffixes.begin(), kLawSuffixes.end(), suffix);
    return law_inputs.at(static_cast<std::size_t>(at - kLawSuffixes.begin()));
  }
};

// The aerodynamic and the inertial aerodynamic sets share the ALP, BET and BNK law inputs; only
// their constants differ (ALPHA or ALPHAI, ...).
constexpr std::size_t kChannelsWithOwnLaws = 6;  // the first six: each prefix once

const std::array<Channel, 9>& channels() {
  static const std::array<Channel, 9> all{
      Channel{"ALP", "angle of attack", input::input_id("ALPHA")},
      Channel{"BET", "sideslip angle", input::input_id("BETA")},
      Channel{"BNK", "bank angle", input::input_id("BNKANG")},
      Channel{"ROL", "roll angle", std::nullopt},
      Channel{"YAW", "yaw angle", std::nullopt},
      Channel{"PIT", "pitch angle", std::nullopt},
      Channel{"ALP", "inertial angle of attack", input::input_id("ALPHAI")},
      Channel{"BET", "inertial sideslip angle", input::input_id("BETAI")},
      Channel{"BNK", "inertial bank angle", input::input_id("BNKANI")},
  };
  return all;
}

// The channels of a set, in its order (steering.hpp): indices into channels().
std::array<std::size_t, 3> set_channels(AngleSet set) {
  switch (set) {
    case AngleSet::aerodynamic: return {0, 1, 2};
    case AngleSet::inertial_euler: return {3, 4, 5};
    case AngleSet::relative_euler: return {4, 5, 3};
    case AngleSet::inertial_aerodynamic: return {6, 7, 8};
  }
  return {0, 1, 2};
}

// Variables computed before the attitude in the equations of motion, or auxiliary outputs of the
// state (docs/simulation.md section 1): what a steering law may take.
bool computed_before_attitude(VariableId v) { return variable_info(v).computed_at == ComputedAt::state; }

// The SI value of one deck unit of `v`'s dimension (the coefficients' argument unit).
double deck_unit_si(const input::Deck& deck, VariableId v) {
  return to_si(1.0, variable_info(v).dimension, deck.units);
}


class SteeringBuilder {
 public:
  SteeringBuilder(const input::Deck& deck, const input::Phase& phase, Diagnostics& out)
      : deck_(deck), phase_(phase), inputs_(phase.inputs), out_(out) {}

  std::optional<sim::SteeringStart> build(dynamics::FlightModel& model) {
    const choices::SteeringOption option = input::choice(inputs_, input::input_id("STEER"), choices::kSteeringOptions);
    sim::SteeringStart start;
    if (option == choices::SteeringOption::rates) {
      model.steering = rate_steering(start);
      for (std::size_t c = 0; c < kChannelsWithOwnLaws; ++c)
        unused_channel(channels()[c], "STEER = 'RATES' steers by body rates");
      for (std::size_t c = kChannelsWithOwnLaws; c < channels().size(); ++c)
        unused_if_set(*channels()[c].constant, "STEER = 'RATES' steers by body rates");
    } else {
      const AngleSet set = option == choices::SteeringOption::inertial   ? AngleSet::inertial_euler
                           : option == choices::SteeringOption::relative ? AngleSet::relative_euler
                           : option == choices::SteeringOption::inertial_aerodynamic
                               ? AngleSet::inertial_aerodynamic
                               : AngleSet::aerodynamic;
      guidance::AngularSteering steering{.set = set, .channels = {}, .constant_angles = {}};
      const std::array<std::size_t, 3> used = set_channels(set);
      for (std::size_t k = 0; k < 3; ++k) steering.channels[k] = channel_law(channels()[used[k]], start.carried[k]);
      const auto not_steered = [&](std::size_t c) {
        return [&, c] {
          return fmt::format("STEER = '{}' does not steer the {}", input::choice_name(choices::kSteeringOptions, option),
                             channels()[c].label);
        };
      };
      const auto prefix_used = [&](std::size_t c) {
        return std::any_of(used.begin(), used.end(), [&](std::size_t u) { return channels()[u].prefix == channels()[c].prefix; });
      };
      for (std::size_t c = 0; c < kChannelsWithOwnLaws; ++c)
        if (!prefix_used(c)) unused_channel(channels()[c], not_steered(c));
      // ALPHAI, BETAI, BNKANI are the inertial aerodynamic channels' constants only (ALPHA, BETA,
      // BNKANG are outputs too, and initialise rate steering: any set may leave them set).
      if (set != AngleSet::inertial_aerodynamic)
        for (std::size_t c = kChannelsWithOwnLaws; c < channels().size(); ++c)
          unused_if_set(*channels()[c].constant, not_steered(c));
      for (const InputId rate : kRateSteeringInputs)
        unused_if_set(rate, "only rate steering (STEER = 'RATES') uses it");
      model.steering = std::move(steering);
    }
    if (!ok_) return std::nullopt;
    return start;
  }

 private:
  // Whether the event's own group set element `e` of `id`.
  [[nodiscard]] bool set_here(InputId id, std::size_t e = 1) const { return phase_.own_inputs.element(id, e) != nullptr; }

  // At the input `at` names (its own line:column), else at the phase's group.
  void report(Diagnostic d, std::optional<InputId> at = std::nullopt) {
    d.loc = input_loc(inputs_, at, phase_.loc);
    out_.add(std::move(d));
    ok_ = false;
  }

  // The reason `why` of a report: text, or a function that formats it, called only when there is
  // something to report (the inputs are checked at every phase start of every trajectory).
  template <class Why>
  static std::string reason(const Why& why) {
    if constexpr (std::is_invocable_v<const Why&>) return why();
    else return std::string(why);
  }

  template <class Why>
  void unused_if_set(InputId id, const Why& why) {
    const input::InputValue* value = phase_.own_inputs.find(id);
    if (!value) return;
    const std::string_view name = input::input_spec(id).name;
    for (std::size_t e = 1; e <= value->elements.size(); ++e)
      if (value->elements[e - 1])
        report(make_diagnostic(messages::steering_input_unused,
                               value->elements.size() > 1 ? fmt::format("{}({})", name, e) : std::string(name),
                               number_text(phase_.event_number), reason(why)),
               id);
  }

  // A channel the steering does not use: none of its law's inputs may be set in the group (its
  // constant ALPHA, BETA, BNKANG may: they are outputs too, and initialise rate steering).
  template <class Why>
  void unused_channel(const Channel& c, const Why& why) {
    for (const char* suffix : {"LAW", "PCV", "TAB", "PLE", "PLV", "FBV", "FBR", "FBD", "KD", "KR"})
      unused_if_set(c.id(suffix), why);
    for (std::size_t e = 2; e <= 4; ++e)
      if (set_here(c.id("PC"), e))
        report(make_diagnostic(messages::steering_input_unused, fmt::format("{}PC({})", c.prefix, e),
                               number_text(phase_.event_number), reason(why)),
               c.id("PC"));
  }

  // Reports a law argument computed after the attitude.
  std::optional<VariableId> argument(InputId id) {
    const std::optional<VariableId> v = inputs_.variable(id);
    if (v && !computed_before_attitude(*v)) {
      report(make_diagnostic(messages::steering_reads_late_variable, input::input_spec(id).name,
                             variable_info(*v).name, number_text(phase_.event_number)),
             id);
      return std::nullopt;
    }
    return v;
  }

  // The channel's constant term when its group sets it (cPC(1), or ALPHA BETA BNKANG); else it is
  // carried, and 0 until start_steering resolves it.
  double constant_term(const Channel& c, bool& carried) {
    if (set_here(c.id("PC"), 1)) {
      if (c.constant && set_here(*c.constant))
        report(make_diagnostic(messages::steering_input_unused, input::input_spec(*c.constant).name,
                               number_text(phase_.event_number), fmt::format("{}PC(1) sets the same constant", c.prefix)),
               *c.constant);
      return *inputs_.real(c.id("PC"), 1);
    }
    if (c.constant && set_here(*c.constant)) return *inputs_.real(*c.constant);
    carried = true;
    return 0.0;
  }

  void missing(const Channel& c, std::string_view law, std::string_view needs) {
    report(make_diagnostic(messages::steering_input_missing, c.label + " channel", number_text(phase_.event_number),
                           law, needs));
  }

  ChannelLaw channel_law(const Channel& c, bool& carried) {
    const choices::ChannelLawKind kind = input::choice(inputs_, c.id("LAW"), choices::kChannelLaws);
    const std::string_view law = input::choice_name(choices::kChannelLaws, kind);
    const auto not_for = [&](std::initializer_list<const char*> suffixes) {
      const auto why = [&] { return fmt::format("the {} channel's law is {} ({}LAW)", c.label, law, c.prefix); };
      for (const char* suffix : suffixes) unused_if_set(c.id(suffix), why);
      if (kind != choices::ChannelLawKind::polynomial)
        for (std::size_t e = 2; e <= 4; ++e)
          if (set_here(c.id("PC"), e))
            report(make_diagnostic(messages::steering_input_unused, fmt::format("{}PC({})", c.prefix, e),
                                   number_text(phase_.event_number), why()),
                   c.id("PC"));
    };
    if (kind == choices::ChannelLawKind::table) {
      not_for({"PCV", "PLE", "PLV", "FBV", "FBR", "FBD", "KD", "KR"});
      if (set_here(c.id("PC"), 1))
        report(make_diagnostic(messages::steering_input_unused, c.prefix + "PC(1)", number_text(phase_.event_number),
                               fmt::format("the {} channel's law is TABLE ({}LAW)", c.label, c.prefix)),
               c.id("PC"));
      return table_law(c);
    }
    if (kind == choices::ChannelLawKind::linear) {
      not_for({"PCV", "TAB", "FBV", "FBR", "FBD", "KD", "KR"});
      return linear_law(c, carried);
    }
    if (kind == choices::ChannelLawKind::feedback) {
      not_for({"PCV", "TAB", "PLE", "PLV"});
      return feedback_law(c, carried);
    }
    not_for({"TAB", "PLE", "PLV", "FBV", "FBR", "FBD", "KD", "KR"});
    return polynomial(c.id("PC"), c.id("PCV"), constant_term(c, carried));
  }

  // Eq. V-62 (and V-45 for the body rates): coefficients from deck units of the argument to SI.
  guidance::PolynomialLaw polynomial(InputId coefficients, InputId argument_input, double c0) {
    guidance::PolynomialLaw law;
    law.argument = argument(argument_input).value_or(variable_id("TDURP"));
    const double unit = deck_unit_si(deck_, law.argument);
    law.coefficients[0] = c0;
    for (std::size_t i = 1; i < 4; ++i)
      law.coefficients[i] = inputs_.real(coefficients, i + 1).value_or(0.0) / std::pow(unit, static_cast<double>(i));
    return law;
  }

  ChannelLaw table_law(const Channel& c) {
    const std::optional<std::string> name = inputs_.text(c.id("TAB"));
    const input::DeckTable* table = name && !name->empty() ? deck_.find_table(*name) : nullptr;
    if (!table) {
      missing(c, "a table (TABLE)", fmt::format("{}TAB, the name of a $TABLE", c.prefix));
      return guidance::PolynomialLaw{};
    }
    std::optional<math::AnyTable> built = math::make_any_table(table->spec, out_);
    if (!built) {
      ok_ = false;
      return guidance::PolynomialLaw{};
    }
    for (VariableId v : table->arguments)
      if (!computed_before_attitude(v))
        report(make_diagnostic(messages::steering_reads_late_variable, fmt::format("{}TAB = '{}'", c.prefix, *name),
                               variable_info(v).name, number_text(phase_.event_number)));
    return guidance::TableLaw{math::VariableTable{std::move(*built), table->arguments, table->multiplier_variable}};
  }

  // Eq. V-64: the designated later event gives the criterion and its value y2.
  ChannelLaw linear_law(const Channel& c, bool& carried) {
    guidance::PiecewiseLinearLaw law;
    law.start_angle_rad = constant_term(c, carried);
    const std::optional<double> event = inputs_.real(c.id("PLE"));
    const std::optional<double> target = inputs_.real(c.id("PLV"));
    if (!event || !target) {
      missing(c, "a piecewise-linear law (LINEAR)", fmt::format("{0}PLE (the later event) and {0}PLV (its angle)", c.prefix));
      return law;
    }
    // A law carried past its event holds the angle it reached there (or its group's c0).
    if (*event <= phase_.event_number && !set_here(c.id("PLE")) && !set_here(c.id("LAW")))
      return guidance::PolynomialLaw{.argument = variable_id("TDURP"), .coefficients = {law.start_angle_rad, 0.0, 0.0, 0.0}};
    const input::Phase* later = deck_.find_phase(*event);
    const std::optional<VariableId> criterion = later ? later->own_inputs.variable(input::input_id("CRITR")) : std::nullopt;
    const std::optional<double> value = later ? later->own_inputs.real(input::input_id("VALUE")) : std::nullopt;
    if (!later || *event <= phase_.event_number || !criterion || !value) {
      report(make_diagnostic(messages::steering_event_not_later, c.prefix + "PLE", number_text(*event),
                             number_text(phase_.event_number)));
      return law;
    }
    if (!computed_before_attitude(*criterion))
      report(make_diagnostic(messages::steering_reads_late_variable, c.prefix + "PLE", variable_info(*criterion).name,
                             number_text(phase_.event_number)));
    law.argument = *criterion;
    law.end_argument = *value;
    law.end_angle_rad = *target;
    return law;
  }

  // Eq. V-65; the gains from deck units of F to SI.
  ChannelLaw feedback_law(const Channel& c, bool& carried) {
    guidance::FeedbackLaw law;
    law.nominal_rad = constant_term(c, carried);
    const std::optional<VariableId> function = argument(c.id("FBV"));
    if (!function) {
      if (!inputs_.variable(c.id("FBV"))) missing(c, "feedback (FEEDBACK)", fmt::format("{}FBV, the steering function", c.prefix));
      return law;
    }
    law.function = *function;
    law.function_rate = argument(c.id("FBR"));
    law.desired = inputs_.real(c.id("FBD")).value_or(0.0);
    const double unit = deck_unit_si(deck_, *function);
    law.displacement_gain = inputs_.real(c.id("KD")).value_or(0.0) / unit;
    law.rate_gain = inputs_.real(c.id("KR")).value_or(0.0) / unit;
    return law;
  }

  guidance::RateSteering rate_steering(sim::SteeringStart& start) {
    guidance::RateSteering steering;
    steering.option = static_cast<std::size_t>(inputs_.integer_or_default(input::input_id("RATOPT")));
    // The six rate polynomials in the order of guidance::given_rates; those the option does not
    // take may not be set in the event's group.
    const std::array<std::string_view, 3> angle_rates =
        steering.option == 9 ? std::array<std::string_view, 3>{"YAWD", "PITD", "ROLD"}
                             : std::array<std::string_view, 3>{"ALPD", "BETD", "BNKD"};
    const std::array<std::string_view, 6> prefixes{"WX", "WY", "WZ", angle_rates[0], angle_rates[1], angle_rates[2]};
    const std::array<bool, 6> option_takes = guidance::given_rates(steering.option);
    for (std::size_t k = 0; k < 6; ++k) {
      const InputId coefficients = *input::find_input(input::GroupKind::gendat, std::string(prefixes[k]) + "PC");
      const InputId argument = *input::find_input(input::GroupKind::gendat, std::string(prefixes[k]) + "PCV");
      if (!option_takes[k]) {
        const std::string why = fmt::format("rate steering option {} (RATOPT) does not take it", steering.option);
        unused_if_set(coefficients, why);
        unused_if_set(argument, why);
        continue;
      }
      guidance::PolynomialLaw law = polynomial(coefficients, argument, inputs_.real(coefficients, 1).value_or(0.0));
      (k < 3 ? steering.body_rates[k] : steering.angle_rates[k - 3]) = law;
    }
    for (std::string_view unused : steering.option == 9 ? std::array<std::string_view, 3>{"ALPD", "BETD", "BNKD"}
                                                        : std::array<std::string_view, 3>{"YAWD", "PITD", "ROLD"})
      for (std::string_view suffix : {"PC", "PCV"})
        unused_if_set(*input::find_input(input::GroupKind::gendat, std::string(unused) + std::string(suffix)),
                      fmt::format("rate steering option {} (RATOPT) does not take it", steering.option));
    // The initial attitude (Eqs. V-42 to V-44): the angles the event's group sets, else the
    // current attitude.
    const auto given = [&](std::size_t first) {
      bool any = false;
      for (std::size_t c = first; c < first + 3; ++c)
        any = any || set_here(channels()[c].id("PC"), 1) || (channels()[c].constant && set_here(*channels()[c].constant));
      return any;
    };
    const auto angle = [&](const Channel& c) {
      if (set_here(c.id("PC"), 1)) return *inputs_.real(c.id("PC"), 1);
      return c.constant && set_here(*c.constant) ? *inputs_.real(*c.constant) : 0.0;
    };
    const bool inertial = given(3), aerodynamic = given(0);
    if (inertial && aerodynamic)
      report(make_diagnostic(messages::steering_input_unused, "ALPHA, BETA, BNKANG (or ALPPC, BETPC, BNKPC)",
                             number_text(phase_.event_number),
                             "the initial attitude of rate steering is given by the inertial Euler angles ROLPC(1), "
                             "YAWPC(1), PITPC(1) too: give one set"));
    start.quaternion = inertial      ? sim::QuaternionStart::inertial
                       : aerodynamic ? sim::QuaternionStart::aerodynamic
                                     : sim::QuaternionStart::current;
    if (inertial) start.initial_angles = {angle(channels()[3]), angle(channels()[4]), angle(channels()[5])};
    if (aerodynamic) start.initial_angles = {angle(channels()[0]), angle(channels()[1]), angle(channels()[2])};
    return steering;
  }

  const input::Deck& deck_;
  const input::Phase& phase_;
  const input::InputSet& inputs_;
  Diagnostics& out_;
  bool ok_ = true;
};

}  // namespace

std::vector<VariableId> variables_read_by(const guidance::Steering& steering) {
  std::vector<VariableId> reads;
  if (const auto* angular = std::get_if<guidance::AngularSteering>(&steering))
    for (const ChannelLaw& law : angular->channels) {
      const std::vector<VariableId> more = guidance::variables_read(law);
      reads.insert(reads.end(), more.begin(), more.end());
    }
  else {
    const auto& rates = std::get<guidance::RateSteering>(steering);
    for (const guidance::PolynomialLaw& rate : rates.body_rates) reads.push_back(rate.argument);
    for (const guidance::PolynomialLaw& rate : rates.angle_rates) reads.push_back(rate.argument);
  }
  return reads;
}

std::optional<sim::SteeringStart> build_steering(const input::Deck& deck, const input::Phase& phase,
                                            dynamics::FlightModel& model, Diagnostics& out) {
  std::optional<sim::SteeringStart> start = SteeringBuilder(deck, phase, out).build(model);
  std::optional<std::array<VariableId, 3>> channel_variables;
  if (const auto* angular = std::get_if<guidance::AngularSteering>(&model.steering))
    channel_variables = guidance::angle_variables(angular->set);
  if (!build_acceleration_steering(deck, phase, channel_variables, model, out)) return std::nullopt;
  return start;
}

}  // namespace openpost::scenario
