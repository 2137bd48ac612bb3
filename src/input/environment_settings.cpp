#include "openpost/input/environment_settings.hpp"

#include <fmt/format.h>

#include <cmath>
#include <variant>

#include "deck_builder.hpp"
#include "choices.hpp"
#include "openpost/atmosphere/factory.hpp"
#include "openpost/input/deck_messages.hpp"
#include "openpost/planet/presets.hpp"

namespace openpost::input {

namespace msg = messages;

namespace {

std::string key(const Phase& p, std::string_view input) {
  return fmt::format("$GENDAT (event {}) / {}", p.event_number, input);
}

const SourceLoc& loc_of(const Phase& p, InputId id) {
  const InputValue* v = p.inputs.find(id);
  return v ? v->loc : p.loc;
}

// Whether a table input names a table: '' switches a carried table off.
bool names_table(const Phase& p, InputId id) {
  const std::optional<std::string> name = p.inputs.text(id);
  return name && !name->empty();
}

class Builder {
 public:
  Builder(const Deck& deck, const Phase& phase, Diagnostics& out) : deck_(deck), phase_(phase), out_(out) {}

  planet::PlanetConstants planet() {
    planet::PlanetConstants c = *planet::planet_preset(phase_.inputs.text_or_default(input_id("PLANET")));
    const auto override_with = [&](InputId id, double& field) {
      if (const auto v = phase_.inputs.real(id)) field = *v;
    };
    override_with(input_id("RE"), c.equatorial_radius_m);
    override_with(input_id("RP"), c.polar_radius_m);
    override_with(input_id("OMEGA"), c.rotation_rate_rad_s);
    override_with(input_id("MU"), c.mu_m3_s2);
    override_with(input_id("J2"), c.j2);
    override_with(input_id("J3"), c.j3);
    override_with(input_id("J4"), c.j4);
    const Diagnostics problems = planet::validate(c);
    for (Diagnostic d : problems.items())
      report(out_, std::move(d), loc_of(phase_, input_id("PLANET")), key(phase_, "PLANET"),
             "a planet with RE >= RP > 0 and MU > 0 (PLANET and RE RP OMEGA MU J2 J3 J4)");
    return c;
  }

  // PLANET = 'SPHERE' is round with RE = RP = 6 371 007.18 m: RE (or RP) alone changes one
  // semi-axis only (each input overrides its constant), which a user asking for a sphere of another
  // radius did not mean. Said where the group sets it.
  void warn_if_sphere_made_oblate() {
    const planet::PlanetConstants c = planet();
    if (phase_.inputs.text_or_default(input_id("PLANET")) != "SPHERE" || c.equatorial_radius_m == c.polar_radius_m) return;
    const bool re = phase_.inputs.set_here(input_id("RE")), rp = phase_.inputs.set_here(input_id("RP"));
    if (re == rp) return;  // both given (an ellipsoid on purpose), or the one carried from an earlier group
    const InputId given = re ? input_id("RE") : input_id("RP");
    report(out_,
           make_diagnostic(msg::kSphereMadeOblate, re ? "RE" : "RP", quantity_text(c.equatorial_radius_m, Dimension::length, deck_.units),
                           quantity_text(c.polar_radius_m, Dimension::length, deck_.units),
                           1.0 - c.polar_radius_m / c.equatorial_radius_m),
           loc_of(phase_, given), key(phase_, re ? "RE" : "RP"), "RE and RP both, equal, for a sphere of another radius");
  }

  planet::GravitySettings gravity() {
    return *planet::gravity_settings_named(phase_.inputs.text_or_default(input_id("GRAV")));
  }

  // `planet` is the phase's planet (planet()): ATM62 = 'POST' takes the geopotential radius of
  // Eq. IV-6 from it.
  atmosphere::AtmosphereSettings atmosphere(const planet::PlanetConstants& planet) {
    const std::string name = phase_.inputs.text_or_default(input_id("ATMOS"));
    Diagnostics ignored;  // the name is one of the schema's choices, which are the model's names
    atmosphere::AtmosphereSettings s = *atmosphere::atmosphere_settings_for(name, ignored);
    if (auto* us62 = std::get_if<atmosphere::Us1962Settings>(&s)) {
      // 'STANDARD': the 1962 standard's own form, with its r0 = 6356.766 km (the settings'
      // default). 'POST': Table IV-1 with R = (RE + RP)/2 of the planet (Eq. IV-6).
      if (phase_.inputs.text(input_id("ATM62")) == "STANDARD")
        us62->thermosphere = atmosphere::Us1962Thermosphere::standard_geometric;
      else
        us62->geopotential_radius_m = 0.5 * (planet.equatorial_radius_m + planet.polar_radius_m);
    }
    if (auto* us76 = std::get_if<atmosphere::Us1976Settings>(&s))
      if (phase_.inputs.text(input_id("ATM76")) == "ENGLISH") us76->constants = atmosphere::Us1976Constants::english_tables;
    // ATMOUT: what the models with a floor do below it (CLAMP, the default, or ERROR).
    const atmosphere::AltitudeOutside outside = choice(phase_.inputs, input_id("ATMOUT"), choices::kAltitudeOutside);
    std::visit(
        [&](auto& model) {
          if constexpr (requires { model.outside; }) model.outside = outside;
        },
        s);
    if (auto* e = std::get_if<atmosphere::ExponentialSettings>(&s)) {
      e->reference_density_kg_m3 = *phase_.inputs.real(input_id("RHO0"));
      e->scale_height_m = *phase_.inputs.real(input_id("HSCALE"));
      e->reference_altitude_m = *phase_.inputs.real(input_id("HREF"));
      e->temperature_K = phase_.inputs.real(input_id("TISO"));
      e->speed_of_sound_m_s = phase_.inputs.real(input_id("CSISO"));
      e->gamma = *phase_.inputs.real(input_id("GAMATM"));
      e->molecular_weight_kg_kmol = *phase_.inputs.real(input_id("MOLWT"));
    }
    if (auto* t = std::get_if<atmosphere::TableAtmosphereSettings>(&s)) {
      const auto pressure = table(input_id("PREST"), "ALTITO");
      const auto temperature = table(input_id("TEMPT"), "ALTITO");
      if (!names_table(phase_, input_id("PREST")) || !names_table(phase_, input_id("TEMPT")))
        report(out_, make_diagnostic(msg::kModelInputMissing, "ATMOS", "TABLE", "PREST and TEMPT"),
               loc_of(phase_, input_id("ATMOS")), key(phase_, "ATMOS"), "PREST = '<table>', TEMPT = '<table>'");
      if (pressure) t->pressure_Pa = *pressure;
      if (temperature) t->temperature_K = *temperature;
      t->density_kg_m3 = table(input_id("DENST"), "ALTITO");
      t->speed_of_sound_m_s = table(input_id("CST"), "ALTITO");
      t->gamma = *phase_.inputs.real(input_id("GAMATM"));
      t->molecular_weight_kg_kmol = *phase_.inputs.real(input_id("MOLWT"));
    }
    return s;
  }

  atmosphere::WindSettings wind() {
    const InputId north = input_id("WINDN"), east = input_id("WINDE"), down = input_id("WINDD");
    const InputId speed = input_id("WINDS"), azimuth = input_id("WINDAZ");
    const auto given = [&](InputId id) { return names_table(phase_, id); };
    const bool components = given(north) || given(east);
    const bool polar = given(speed) || given(azimuth);
    if (components && polar) {
      const InputId later = given(speed) ? speed : azimuth;
      report(out_, make_diagnostic(msg::kWindFormConflict, "WINDN, WINDE", "WINDS, WINDAZ"), loc_of(phase_, later),
             key(phase_, input_spec(later).name), "one form of the wind");
      return atmosphere::CalmWindSettings{};
    }
    if (polar) {
      if (!given(speed) || !given(azimuth)) {
        const InputId present = given(speed) ? speed : azimuth;
        const InputId missing = present == speed ? azimuth : speed;
        report(out_, make_diagnostic(msg::kWindIncomplete, input_spec(present).name, input_spec(missing).name),
               loc_of(phase_, present), key(phase_, input_spec(present).name), "WINDS and WINDAZ together");
        return atmosphere::CalmWindSettings{};
      }
      atmosphere::WindSpeedAzimuthSettings w;
      w.speed_m_s = table(speed, {}).value_or(math::TableSpec{});
      w.azimuth_rad = table(azimuth, {}).value_or(math::TableSpec{});
      w.down_m_s = table(down, {});
      w.azimuth_bias_rad = *phase_.inputs.real(input_id("WINDAB"));
      w.scale = phase_.inputs.real_or_default(input_id("WNDSCL"));
      return w;
    }
    if (components || given(down)) {
      atmosphere::WindComponentSettings w;
      w.north_m_s = table(north, {});
      w.east_m_s = table(east, {});
      w.down_m_s = table(down, {});
      w.scale = phase_.inputs.real_or_default(input_id("WNDSCL"));
      return w;
    }
    return atmosphere::CalmWindSettings{};
  }

  // ATMSCL, reported unless > 0.
  double density_scale() {
    const InputId id = input_id("ATMSCL");
    const double scale = phase_.inputs.real_or_default(id);
    if (!(scale > 0.0 && std::isfinite(scale)))
      report(out_, make_diagnostic(msg::kOutOfRange, "ATMSCL", scale), loc_of(phase_, id), key(phase_, "ATMSCL"),
             "a finite number > 0");
    return scale;
  }

 private:
  // The table an input names (validated by the deck builder), checking its argument if one is
  // required.
  std::optional<math::TableSpec> table(InputId id, std::string_view required_argument) {
    const std::optional<std::string> name = phase_.inputs.text(id);
    if (!name || name->empty()) return std::nullopt;
    const DeckTable* t = deck_.find_table(*name);
    if (!t) return std::nullopt;
    const bool argument_ok = t->arguments.size() == 1 &&
                             (required_argument.empty() || variable_info(t->arguments[0]).name == required_argument);
    if (!argument_ok) {
      report(out_,
             make_diagnostic(msg::kTableArgument, t->spec.name, input_spec(id).name,
                             required_argument.empty() ? "a single variable" : required_argument),
             loc_of(phase_, id), key(phase_, input_spec(id).name),
             fmt::format("ARGS = '{}'", required_argument.empty() ? "ALTITO" : required_argument));
      return std::nullopt;
    }
    return t->spec;
  }

  const Deck& deck_;
  const Phase& phase_;
  Diagnostics& out_;
};

}  // namespace

void check_environment(const Deck& deck, const Phase& phase, Diagnostics& out) {
  Builder(deck, phase, out).warn_if_sphere_made_oblate();
}

std::optional<EnvironmentSettings> environment_settings(const Deck& deck, const Phase& phase, Diagnostics& out) {
  const std::size_t errors = out.error_count();
  Builder b(deck, phase, out);
  const planet::PlanetConstants planet = b.planet();
  EnvironmentSettings s{planet, b.gravity(), b.atmosphere(planet), b.wind(), b.density_scale()};
  if (out.error_count() != errors) return std::nullopt;
  Diagnostics model_problems;
  if (!atmosphere::validate_atmosphere(s.atmosphere, model_problems))
    for (Diagnostic d : model_problems.items())
      report(out, std::move(d), loc_of(phase, input_id("ATMOS")), key(phase, "ATMOS"), "a valid atmosphere");
  model_problems = Diagnostics{};
  if (!atmosphere::make_wind(s.wind, model_problems))
    for (Diagnostic d : model_problems.items())
      report(out, std::move(d), phase.loc, key(phase, "WINDN"), "wind tables of one and the same argument");
  if (out.error_count() != errors) return std::nullopt;
  return s;
}

}  // namespace openpost::input
