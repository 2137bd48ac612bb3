#include "openpost/planet/gravity_settings.hpp"

#include <array>
#include <cstddef>
#include <utility>

#include "openpost/core/text.hpp"
#include "openpost/planet/messages.hpp"

namespace openpost::planet {

namespace {

struct NamedModel {
  std::string_view name;
  GravitySettings settings;
};

constexpr std::array kModels{
    NamedModel{"POINT", PointMassGravitySettings{}},
    NamedModel{"J2", ZonalGravitySettings{.max_degree = 2}},
    NamedModel{"J4", ZonalGravitySettings{.max_degree = 4}},
};

constexpr std::array<std::string_view, kModels.size()> kModelNames = [] {
  std::array<std::string_view, kModels.size()> names{};
  for (std::size_t i = 0; i < kModels.size(); ++i) names[i] = kModels[i].name;
  return names;
}();

}  // namespace

Diagnostics validate(const GravitySettings& settings) {
  Diagnostics out;
  if (const auto* zonal = std::get_if<ZonalGravitySettings>(&settings)) {
    if (zonal->max_degree < ZonalGravitySettings::kMinDegree ||
        zonal->max_degree > ZonalGravitySettings::kMaxDegree) {
      Diagnostic d =
          make_diagnostic(messages::gravity_degree_unsupported, zonal->max_degree,
                          ZonalGravitySettings::kMinDegree, ZonalGravitySettings::kMaxDegree);
      d.expected = "2, 3 or 4";
      out.add(std::move(d));
    }
  }
  return out;
}

std::span<const std::string_view> gravity_model_names() { return kModelNames; }

std::optional<GravitySettings> gravity_settings_named(std::string_view name) {
  for (const NamedModel& m : kModels)
    if (equal_ignoring_case(m.name, name)) return m.settings;
  return std::nullopt;
}

}  // namespace openpost::planet
