#pragma once
// Settings to models (STYLE.md P2), and the deck names of the models (DECK.md: ATMOS).
//
//   Diagnostics diags;
//   auto settings = atmosphere_settings_for("US1976", diags);   // default settings of a name
//   auto atmosphere = make_atmosphere(*settings, diags);        // nullptr if diags has errors
//   AtmosphereState air = atmosphere->evaluate(altitude_m);

#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "openpost/atmosphere/atmosphere.hpp"
#include "openpost/atmosphere/settings.hpp"
#include "openpost/core/diagnostic.hpp"

namespace openpost::atmosphere {

// 'NONE', 'US1962', 'US1976', 'PATRICK1963', 'EXPONENTIAL', 'TABLE': the order of the
// alternatives of AtmosphereSettings.
[[nodiscard]] std::span<const std::string_view> atmosphere_names();

// The deck name of the model `settings` selects.
[[nodiscard]] std::string_view atmosphere_name(const AtmosphereSettings& settings);

// The default settings of the model called `name` (ASCII case ignored). An unknown name appends
// ATMOSPHERE_NAME_UNKNOWN (with the allowed names and the nearest one) to `out`.
[[nodiscard]] std::optional<AtmosphereSettings> atmosphere_settings_for(std::string_view name, Diagnostics& out);

// Appends every problem of `settings` to `out` (values out of range, invalid tables); true if none.
bool validate_atmosphere(const AtmosphereSettings& settings, Diagnostics& out);

// The model, or nullptr with every problem appended to `out`.
[[nodiscard]] std::unique_ptr<Atmosphere> make_atmosphere(const AtmosphereSettings& settings, Diagnostics& out);

// Throwing convenience for tests and code-built settings: DiagnosticError with the first problem.
[[nodiscard]] std::unique_ptr<Atmosphere> make_atmosphere(const AtmosphereSettings& settings);

}  // namespace openpost::atmosphere
