#include "openpost/atmosphere/wind.hpp"

#include <array>
#include <cmath>
#include <utility>

#include "openpost/atmosphere/messages.hpp"

namespace openpost::atmosphere {

namespace {

constexpr std::string_view components_name = "component (north, east, down)";
constexpr std::string_view speed_azimuth_name = "speed-azimuth";

// Builds each given table and checks that they share one argument name.
class TableSet {
 public:
  explicit TableSet(Diagnostics& out) : out_(out) {}

  std::optional<math::Table1D> add(const std::optional<math::TableSpec>& spec) {
    if (!spec) return std::nullopt;
    auto table = math::make_table<1>(*spec, out_);
    if (!table) {
      clean_ = false;
      return std::nullopt;
    }
    const std::string_view argument =
        spec->argument_names.empty() ? std::string_view() : std::string_view(spec->argument_names.front());
    if (!argument.empty()) {
      if (argument_owner_.empty()) {
        argument_ = std::string(argument);
        argument_owner_ = spec->name;
      } else if (argument != argument_) {
        Diagnostic d = make_diagnostic(messages::wind_argument_mismatch, spec->name, argument, argument_owner_, argument_);
        d.loc = spec->loc;
        out_.add(std::move(d));
        clean_ = false;
      }
    }
    return table;
  }
  void missing(std::string_view option, std::string_view role) {
    out_.add(make_diagnostic(messages::wind_table_missing, option, role));
    clean_ = false;
  }
  [[nodiscard]] bool clean() const { return clean_; }
  [[nodiscard]] const std::string& argument() const { return argument_; }

 private:
  Diagnostics& out_;
  bool clean_ = true;
  std::string argument_;
  std::string argument_owner_;
};

}  // namespace

Vec3 Wind::wind_G(double argument) const {
  const double down = down_ ? down_->evaluate({argument}) : 0.0;
  switch (mode_) {
    case Mode::calm: return Vec3::Zero();
    case Mode::components:
      return scale_ * Vec3(first_ ? first_->evaluate({argument}) : 0.0, second_ ? second_->evaluate({argument}) : 0.0,
                           down);
    case Mode::speed_azimuth: {
      const double speed = first_->evaluate({argument});
      const double azimuth = second_->evaluate({argument}) + azimuth_bias_rad_;
      return scale_ * Vec3(speed * std::cos(azimuth), speed * std::sin(azimuth), down);  // Eq. IV-16
    }
  }
  return Vec3::Zero();
}

std::optional<Wind> make_wind(const WindSettings& settings, Diagnostics& out) {
  Wind wind;
  TableSet tables(out);
  bool valid = true;
  const auto check_scale = [&](std::string_view form, double scale) {
    wind.scale_ = scale;
    if (std::isfinite(scale) && scale > 0.0) return;
    out.add(make_diagnostic(messages::setting_invalid, form, "scale", scale, "a finite number > 0"));
    valid = false;
  };
  if (const auto* c = std::get_if<WindComponentSettings>(&settings)) {
    wind.mode_ = Wind::Mode::components;
    wind.first_ = tables.add(c->north_m_s);
    wind.second_ = tables.add(c->east_m_s);
    wind.down_ = tables.add(c->down_m_s);
    if (!c->north_m_s && !c->east_m_s && !c->down_m_s) tables.missing(components_name, "north, east or down");
    check_scale(components_name, c->scale);
  } else if (const auto* s = std::get_if<WindSpeedAzimuthSettings>(&settings)) {
    wind.mode_ = Wind::Mode::speed_azimuth;
    wind.first_ = tables.add(s->speed_m_s);
    wind.second_ = tables.add(s->azimuth_rad);
    wind.down_ = tables.add(s->down_m_s);
    wind.azimuth_bias_rad_ = s->azimuth_bias_rad;
    if (!std::isfinite(s->azimuth_bias_rad)) {
      out.add(make_diagnostic(messages::setting_invalid, speed_azimuth_name, "azimuth_bias_rad", s->azimuth_bias_rad,
                              "a finite number"));
      valid = false;
    }
    check_scale(speed_azimuth_name, s->scale);
  }
  if (!tables.clean() || !valid) return std::nullopt;
  wind.argument_name_ = tables.argument();
  return wind;
}

Wind make_wind(const WindSettings& settings) {
  Diagnostics diags;
  auto wind = make_wind(settings, diags);
  if (!wind) throw DiagnosticError(diags.items().front());
  return std::move(*wind);
}

void Wind::add_clamp_counts(math::TableClampCounts& counts) const {
  for (const std::optional<math::Table1D>* table : {&first_, &second_, &down_})
    if (*table) math::add_clamp_count(counts, (*table)->name(), (*table)->clamp_count());
}

}  // namespace openpost::atmosphere
