#include "openpost/planet/presets.hpp"

#include <array>
#include <cstddef>

#include "openpost/core/text.hpp"

namespace openpost::planet {

namespace {

struct Preset {
  std::string_view name;
  PlanetConstants constants;
};

constexpr std::array kPresets{
    Preset{"FISHER1960", kFisher1960},
    Preset{"SMITHSONIAN", kSmithsonian},
    Preset{"WGS84", kWgs84},
    Preset{"SPHERE", kSphere},
};

constexpr std::array<std::string_view, kPresets.size()> kPresetNames = [] {
  std::array<std::string_view, kPresets.size()> names{};
  for (std::size_t i = 0; i < kPresets.size(); ++i) names[i] = kPresets[i].name;
  return names;
}();

}  // namespace

std::span<const std::string_view> planet_preset_names() { return kPresetNames; }

std::optional<PlanetConstants> planet_preset(std::string_view name) {
  for (const Preset& p : kPresets)
    if (equal_ignoring_case(p.name, name)) return p.constants;
  return std::nullopt;
}

}  // namespace openpost::planet
