#include "openpost/atmosphere/factory.hpp"

#include "openpost/core/text.hpp"

#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <variant>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "openpost/atmosphere/messages.hpp"
#include "openpost/atmosphere/patrick1963.hpp"
#include "openpost/atmosphere/simple_models.hpp"
#include "openpost/atmosphere/us1962.hpp"
#include "openpost/atmosphere/us1976.hpp"
#include "openpost/core/nearest_name.hpp"
#include "openpost/math/table.hpp"

namespace openpost::atmosphere {

namespace {

constexpr std::array<std::string_view, 6> names{"NONE", "US1962", "US1976", "PATRICK1963", "EXPONENTIAL", "TABLE"};
static_assert(names.size() == std::variant_size_v<AtmosphereSettings>);

// Every alternative, default-constructed, in variant order.
template <std::size_t... I>
std::array<AtmosphereSettings, sizeof...(I)> default_alternatives(std::index_sequence<I...>) {
  return {AtmosphereSettings(std::in_place_index<I>)...};
}

// Appends ATMOSPHERE_SETTING_INVALID unless `ok`.
class Checker {
 public:
  Checker(std::string_view model, Diagnostics& out) : model_(model), out_(out) {}

  void require(bool ok, std::string_view setting, double value, std::string_view requirement) {
    if (ok) return;
    Diagnostic d = make_diagnostic(messages::setting_invalid, model_, setting, value, requirement);
    d.key_path = fmt::format("ATMOS = '{}' / {}", model_, setting);
    d.expected = std::string(requirement);
    out_.add(std::move(d));
    clean_ = false;
  }
  void positive(std::string_view setting, double value) {
    require(std::isfinite(value) && value > 0.0, setting, value, "a finite number > 0");
  }
  void finite(std::string_view setting, double value) { require(std::isfinite(value), setting, value, "a finite number"); }
  void gas(double gamma, double molecular_weight, const SutherlandConstants& sutherland) {
    require(std::isfinite(gamma) && gamma > 1.0, "gamma", gamma, "a finite number > 1");
    positive("molecular_weight_kg_kmol", molecular_weight);
    positive("sutherland.beta_kg_m_s_sqrtK", sutherland.beta_kg_m_s_sqrtK);
    require(std::isfinite(sutherland.s_K) && sutherland.s_K >= 0.0, "sutherland.s_K", sutherland.s_K,
            "a finite number >= 0");
  }
  void table(const math::TableSpec& spec) { clean_ = math::check_table_spec(spec, 1, out_) && clean_; }
  [[nodiscard]] bool clean() const { return clean_; }

 private:
  std::string_view model_;
  Diagnostics& out_;
  bool clean_ = true;
};

void check(const NoAtmosphereSettings&, Checker&) {}
void check(const Us1976Settings&, Checker&) {}
void check(const Patrick1963Settings&, Checker&) {}
void check(const Us1962Settings& s, Checker& c) { c.positive("geopotential_radius_m", s.geopotential_radius_m); }
void check(const ExponentialSettings& s, Checker& c) {
  c.positive("reference_density_kg_m3", s.reference_density_kg_m3);
  c.positive("scale_height_m", s.scale_height_m);
  c.finite("reference_altitude_m", s.reference_altitude_m);
  if (s.temperature_K) c.positive("temperature_K", *s.temperature_K);
  if (s.speed_of_sound_m_s) c.positive("speed_of_sound_m_s", *s.speed_of_sound_m_s);
  c.gas(s.gamma, s.molecular_weight_kg_kmol, s.sutherland);
}
void check(const TableAtmosphereSettings& s, Checker& c) {
  c.table(s.pressure_Pa);
  c.table(s.temperature_K);
  if (s.density_kg_m3) c.table(*s.density_kg_m3);
  if (s.speed_of_sound_m_s) c.table(*s.speed_of_sound_m_s);
  c.gas(s.gamma, s.molecular_weight_kg_kmol, s.sutherland);
}

std::optional<math::Table1D> optional_table(const std::optional<math::TableSpec>& spec) {
  if (!spec) return std::nullopt;
  return math::Table1D::from_spec(*spec);
}

std::unique_ptr<Atmosphere> build(const NoAtmosphereSettings&) { return std::make_unique<VacuumAtmosphere>(); }
std::unique_ptr<Atmosphere> build(const Us1962Settings& s) { return std::make_unique<Us1962Atmosphere>(s); }
std::unique_ptr<Atmosphere> build(const Us1976Settings& s) {
  return std::make_unique<Us1976Atmosphere>(s.constants, s.outside);
}
std::unique_ptr<Atmosphere> build(const Patrick1963Settings& s) {
  return std::make_unique<Patrick1963Atmosphere>(Patrick1963Atmosphere::tabulated_rows(), s.outside);
}
std::unique_ptr<Atmosphere> build(const ExponentialSettings& s) { return std::make_unique<ExponentialAtmosphere>(s); }
std::unique_ptr<Atmosphere> build(const TableAtmosphereSettings& s) {
  return std::make_unique<TableAtmosphere>(s, math::Table1D::from_spec(s.pressure_Pa),
                                           math::Table1D::from_spec(s.temperature_K), optional_table(s.density_kg_m3),
                                           optional_table(s.speed_of_sound_m_s));
}

}  // namespace

std::span<const std::string_view> atmosphere_names() { return names; }

std::string_view atmosphere_name(const AtmosphereSettings& settings) { return names[settings.index()]; }

std::optional<AtmosphereSettings> atmosphere_settings_for(std::string_view name, Diagnostics& out) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (equal_ignoring_case(name, names[i])) {
      return default_alternatives(std::make_index_sequence<std::variant_size_v<AtmosphereSettings>>{})[i];
    }
  }
  Diagnostic d = make_diagnostic(messages::name_unknown, name);
  d.key_path = "ATMOS";
  d.expected = fmt::format("one of '{}'", fmt::join(names, "', '"));
  if (auto nearest = nearest_name(name, names)) d.suggestion = fmt::format("did you mean '{}'?", *nearest);
  out.add(std::move(d));
  return std::nullopt;
}

bool validate_atmosphere(const AtmosphereSettings& settings, Diagnostics& out) {
  Checker checker(atmosphere_name(settings), out);
  std::visit([&](const auto& s) { check(s, checker); }, settings);
  return checker.clean();
}

std::unique_ptr<Atmosphere> make_atmosphere(const AtmosphereSettings& settings, Diagnostics& out) {
  if (!validate_atmosphere(settings, out)) return nullptr;
  return std::visit([](const auto& s) { return build(s); }, settings);
}

std::unique_ptr<Atmosphere> make_atmosphere(const AtmosphereSettings& settings) {
  Diagnostics diags;
  auto atmosphere = make_atmosphere(settings, diags);
  if (!atmosphere) throw DiagnosticError(diags.items().front());
  return atmosphere;
}

}  // namespace openpost::atmosphere
