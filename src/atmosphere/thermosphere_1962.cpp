#include "thermosphere_1962.hpp"

#include <array>

namespace openpost::atmosphere::detail {

std::vector<LayerBase> thermosphere_1962_layers() {
  // h_B (km geometric) and T_MB (K): U.S. Standard Atmosphere 1962, Table I (numerical_data.md
  // section 3, us1962_layers.csv); manual Table IV-3.
  constexpr std::array<std::array<double, 2>, 14> rows{{{90, 180.65},
                                                        {100, 210.65},
                                                        {110, 260.65},
                                                        {120, 360.65},
                                                        {150, 960.65},
                                                        {160, 1110.65},
                                                        {170, 1210.65},
                                                        {190, 1350.65},
                                                        {230, 1550.65},
                                                        {300, 1830.65},
                                                        {400, 2160.65},
                                                        {500, 2420.65},
                                                        {600, 2590.65},
                                                        {700, 2700.65}}};
  std::vector<LayerBase> bases;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double lapse_K_km =
        i + 1 < rows.size() ? (rows[i + 1][1] - rows[i][1]) / (rows[i + 1][0] - rows[i][0]) : 0.0;
    bases.push_back({rows[i][0] * 1000.0, rows[i][1], lapse_K_km / 1000.0, 0.0});
  }
  return bases;
}

}  // namespace openpost::atmosphere::detail
