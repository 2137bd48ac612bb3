#include "openpost/atmosphere/us1976_thermosphere.hpp"

#include <array>

namespace openpost::atmosphere {

namespace {

// Geometric altitude (m), pressure (Pa), molecular weight (kg/kmol) from 86 to 1000 km: the
// 1976 standard's published tables of p and M, as transcribed in
// ../shared/reference/us1976_upper_table.csv (p and M columns; the same values appear in
// several independent transcriptions, numerical_data.md 3.3), with two changes:
// - at 86 km, unrounded values, so that the thermosphere meets the layers below without a jump:
//   p = 0.37338053 Pa, the layers' value at Z = 86 km (H = 84.85205 km', just above the
//   84.852-km' base whose P_7 is 0.3733836 Pa), and M = M0 x 0.999579 = 28.952206 kg/kmol (the
//   standard's M/M0 at 86 km); the table prints both rounded, 0.37338 and 28.95;
// - the standard's published value at 100 km (p = 3.2011e-2 Pa, M = 28.40, as reproduced in
//   the COESA.jl and poliastro test suites, us1976_reference.csv), which the 2-km table steps
//   over: between 99 and 101 km the profile bends sharply (the slope of ln p changes by 4 %
//   within 1 km), and a cubic through 97-103 km alone misses it by 2.0e-3.
constexpr std::array<Us1976TableRow, 88> kUs1976ThermosphereRows{{
    {86e3, 0.37338053, 28.952206},
    {87e3, 0.31259, 28.95},
    {88e3, 0.26173, 28.94},
    {89e3, 0.21919, 28.93},
    {90e3, 0.18359, 28.91},
    {91e3, 0.15381, 28.89},
    {93e3, 0.10801, 28.82},
    {95e3, 0.075966, 28.73},
    {97e3, 0.053571, 28.62},
    {99e3, 0.037948, 28.48},
    {100e3, 0.032011, 28.40},
    {101e3, 0.027192, 28.3},
    {103e3, 0.019742, 28.1},
    {105e3, 0.014477, 27.88},
    {107e3, 0.010751, 27.64},
    {109e3, 0.0081142, 27.39},
    {110e3, 0.0071042, 27.27},
    {111e3, 0.0062614, 27.14},
    {112e3, 0.0055547, 27.02},
    {113e3, 0.004957, 26.9},
    {114e3, 0.0044473, 26.79},
    {115e3, 0.0040096, 26.68},
    {116e3, 0.0036312, 26.58},
    {117e3, 0.0033022, 26.48},
    {118e3, 0.0030144, 26.38},
    {119e3, 0.0027615, 26.29},
    {120e3, 0.0025382, 26.2},
    {125e3, 0.0017354, 25.8},
    {130e3, 0.0012505, 25.44},
    {135e3, 0.00093568, 25.09},
    {140e3, 0.00072028, 24.75},
    {145e3, 0.00056691, 24.42},
    {150e3, 0.00045422, 24.1},
    {160e3, 0.00030395, 23.49},
    {170e3, 0.0002121, 22.9},
    {180e3, 0.00015271, 22.34},
    {190e3, 0.00011266, 21.81},
    {200e3, 8.4736e-05, 21.3},
    {210e3, 6.4756e-05, 20.83},
    {220e3, 5.0149e-05, 20.37},
    {230e3, 3.9276e-05, 19.95},
    {240e3, 3.1059e-05, 19.56},
    {250e3, 2.4767e-05, 19.19},
    {260e3, 1.9894e-05, 18.85},
    {270e3, 1.6083e-05, 18.53},
    {280e3, 1.3076e-05, 18.24},
    {290e3, 1.0683e-05, 17.97},
    {300e3, 8.7704e-06, 17.73},
    {310e3, 7.2285e-06, 17.5},
    {320e3, 5.9796e-06, 17.29},
    {330e3, 4.963e-06, 17.09},
    {340e3, 4.132e-06, 16.91},
    {350e3, 3.4498e-06, 16.74},
    {360e3, 2.8878e-06, 16.57},
    {370e3, 2.4234e-06, 16.42},
    {380e3, 2.0384e-06, 16.27},
    {390e3, 1.7184e-06, 16.13},
    {400e3, 1.4518e-06, 15.98},
    {410e3, 1.2291e-06, 15.84},
    {420e3, 1.0427e-06, 15.7},
    {430e3, 8.8645e-07, 15.55},
    {440e3, 7.5517e-07, 15.4},
    {450e3, 6.4468e-07, 15.25},
    {460e3, 5.5155e-07, 15.08},
    {470e3, 4.7292e-07, 14.91},
    {480e3, 4.0642e-07, 14.73},
    {490e3, 3.5011e-07, 14.54},
    {500e3, 3.0236e-07, 14.33},
    {525e3, 2.12e-07, 13.76},
    {550e3, 1.5137e-07, 13.09},
    {575e3, 1.1028e-07, 12.34},
    {600e3, 8.213e-08, 11.51},
    {625e3, 6.2601e-08, 10.62},
    {650e3, 4.8865e-08, 9.72},
    {675e3, 3.9048e-08, 8.83},
    {700e3, 3.1908e-08, 8.0},
    {725e3, 2.6611e-08, 7.24},
    {750e3, 2.2599e-08, 6.58},
    {775e3, 1.9493e-08, 6.01},
    {800e3, 1.7036e-08, 5.54},
    {825e3, 1.5051e-08, 5.16},
    {850e3, 1.3415e-08, 4.85},
    {875e3, 1.2043e-08, 4.6},
    {900e3, 1.0873e-08, 4.4},
    {925e3, 9.8635e-09, 4.25},
    {950e3, 8.9816e-09, 4.12},
    {975e3, 8.2043e-09, 4.02},
    {1000e3, 7.5138e-09, 3.94},
}};

}  // namespace

std::span<const Us1976TableRow> Us1976Thermosphere::published_rows() { return kUs1976ThermosphereRows; }

}  // namespace openpost::atmosphere
