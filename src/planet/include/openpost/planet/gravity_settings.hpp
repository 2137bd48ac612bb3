#pragma once
// Which gravitational field to fly (deck GRAV = 'POINT' | 'J2' | 'J4'): a settings variant
// (STYLE.md P2) that make_gravity_field (gravity_field.hpp) turns into a field, together with the
// planet's MU, RE and J2-J4 (planet_constants.hpp).

#include <optional>
#include <span>
#include <string_view>
#include <variant>

#include "openpost/core/diagnostic.hpp"

namespace openpost::planet {

// Inverse-square attraction of a point mass: MU only.
struct PointMassGravitySettings {};

// The zonal field of Eq. IV-2 up to degree `max_degree`: 2 takes J2 alone, 3 adds J3, 4 adds J4
// (the planet's J3, J4 are ignored above the degree asked for).
struct ZonalGravitySettings {
  static constexpr int kMinDegree = 2;
  static constexpr int kMaxDegree = 4;
  int max_degree = kMaxDegree;
};

using GravitySettings = std::variant<PointMassGravitySettings, ZonalGravitySettings>;

// Every problem with `settings` (a degree outside 2..4); empty when it can be built.
[[nodiscard]] Diagnostics validate(const GravitySettings& settings);

// The deck's names: POINT (point mass), J2 (zonal to degree 2), J4 (zonal to degree 4).
[[nodiscard]] std::span<const std::string_view> gravity_model_names();

// The settings that `name` (ASCII case-insensitive) stands for, if it is one of the names above.
[[nodiscard]] std::optional<GravitySettings> gravity_settings_named(std::string_view name);

}  // namespace openpost::planet
