#pragma once
// The NESC atmospheric sphere check-cases that OpenPOST is validated on (NASA/TM-2015-218675;
// data and set-up: ../shared/refdata/nesc/README.md), the quantities compared, and the
// acceptance tolerances. This is the one place the tolerances live (docs/validation.md).

#include <array>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace openpost::validation {

// Acceptance bounds on |OpenPOST - SIM 05| at the checkpoints, from issue 5.
struct Tolerances {
  double altitude_ft;
  double velocity_ft_s;  // each Earth-relative N, E, D component
  double angle_deg;      // geodetic latitude and longitude
};

struct NescCase {
  int number;
  std::string_view folder;  // under <refdata>/nesc/
  std::string_view title;
  Tolerances tolerances;
};

// One compared quantity: our trajectory.csv column (ENGLISH units) and the NESC column.
struct Quantity {
  std::string_view ours;
  std::string_view nesc;
  double tolerance;
};

// The times at which the tolerances apply, s (issue 5: every 10 s of the 30-s runs).
inline constexpr std::array<double, 4> kCheckpoints_s{0.0, 10.0, 20.0, 30.0};

// SIM 05 is the reference: it records every column at 0.01 s, and with SIM 04 and SIM 06 it is
// one of the three tools that agree best (README: "Use SIMs 04-06 as the reference", and NESC
// used SIMs 4, 5 and 6 as its basis). SIM 04 is reported beside it for information.
inline constexpr int kReferenceSim = 5;
inline constexpr int kInformationSim = 4;

[[nodiscard]] std::span<const NescCase> nesc_cases();
[[nodiscard]] std::optional<NescCase> nesc_case(int number);

// Altitude, latitude, longitude and the three Earth-relative velocity components in local
// North-East-Down axes (`feVelocity_ft_s_X/Y/Z`, README 1.1), with this case's tolerances.
[[nodiscard]] std::array<Quantity, 6> compared_quantities(const NescCase& c);

// <refdata>/nesc/<folder>/Atmos_NN_sim_0S.csv
[[nodiscard]] std::filesystem::path sim_file(const std::filesystem::path& refdata_dir, const NescCase& c, int sim);

}  // namespace openpost::validation
