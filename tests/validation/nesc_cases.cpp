#include "nesc_cases.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace openpost::validation {

namespace {

// Issue 5's acceptance figures: altitude within 0.005 ft in cases 1 to 7 and 0.05 ft in case 9;
// each Earth-relative velocity component within 0.001 ft/s (0.005 ft/s in case 9); latitude and
// longitude within 2e-8 deg. For scale (README tables, t = 30 s): SIM 04 and SIM 05 differ by
// 0.001 ft in altitude and 1.5e-4 ft/s in descent rate in cases 4, 6 and 7, and by 0.0105 ft and
// 6.1e-4 ft/s in case 9; SIM 05's English-unit atmosphere alone puts an SI US 1976 about 0.001 ft
// from it in the drop cases (README 1.4).
constexpr Tolerances kDropCase{.altitude_ft = 0.005, .velocity_ft_s = 0.001, .angle_deg = 2e-8};
constexpr Tolerances kCannonball{.altitude_ft = 0.05, .velocity_ft_s = 0.005, .angle_deg = 2e-8};

constexpr std::array kCases{
    NescCase{1, "Atmos_01_DroppedSphere", "dragless sphere, rotating WGS-84, J2", kDropCase},
    NescCase{4, "Atmos_04_DroppedSphereRoundNonRotation", "sphere with drag, round non-rotating Earth, 1/R^2", kDropCase},
    NescCase{6, "Atmos_06_DroppedSphereEllipsoidalNoWind", "sphere with drag, rotating WGS-84, J2, still air", kDropCase},
    NescCase{7, "Atmos_07_DroppedSphereSteadyWind", "case 6 in a 20 ft/s wind from the West", kDropCase},
    NescCase{9, "Atmos_09_EastwardCannonball", "sphere launched 45 deg eastward from the Equator", kCannonball},
};

}  // namespace

std::span<const NescCase> nesc_cases() { return kCases; }

std::optional<NescCase> nesc_case(int number) {
  const auto found = std::find_if(kCases.begin(), kCases.end(), [number](const NescCase& c) { return c.number == number; });
  if (found == kCases.end()) return std::nullopt;
  return *found;
}

std::array<Quantity, 6> compared_quantities(const NescCase& c) {
  const Tolerances& t = c.tolerances;
  return {{
      {"ALTITO[ft]", "altitudeMsl_ft", t.altitude_ft},
      {"GDLAT[deg]", "latitude_deg", t.angle_deg},
      {"LONG[deg]", "longitude_deg", t.angle_deg},
      {"UR[ft/s]", "feVelocity_ft_s_X", t.velocity_ft_s},
      {"VR[ft/s]", "feVelocity_ft_s_Y", t.velocity_ft_s},
      {"WR[ft/s]", "feVelocity_ft_s_Z", t.velocity_ft_s},
  }};
}

std::filesystem::path sim_file(const std::filesystem::path& refdata_dir, const NescCase& c, int sim) {
  return refdata_dir / "nesc" / std::string(c.folder) / fmt::format("Atmos_{:02d}_sim_{:02d}.csv", c.number, sim);
}

}  // namespace openpost::validation
