// Cost of the attitude matrices built every derivative evaluation: [IB] = [AB][GA][IG] and the
// quaternion path [LB] from Eq. III-4.

#include <benchmark/benchmark.h>

#include "openpost/math/angle_extraction.hpp"
#include "openpost/math/frames.hpp"
#include "openpost/math/quaternion.hpp"

namespace {

using namespace openpost::math;

void BM_BodyMatrixFromAerodynamicAngles(benchmark::State& state) {
  double lat = 0.5, lon = -1.4, az = 1.6, gamma = 0.2;
  const AerodynamicAngles aero{0.1, 0.02, 0.15};
  for (auto _ : state) {
    benchmark::DoNotOptimize(lat);
    const openpost::Mat3 C_BI = make_C_BA(aero) * make_C_AG(az, gamma) * make_C_GI(lat, lon);
    benchmark::DoNotOptimize(C_BI);
  }
}
BENCHMARK(BM_BodyMatrixFromAerodynamicAngles);

void BM_BodyMatrixFromQuaternion(benchmark::State& state) {
  Quaternion q = quaternion_from_inertial_euler({0.1, 0.2, 1.3});
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    const openpost::Mat3 C_BL = make_C_BL(q);
    benchmark::DoNotOptimize(C_BL);
  }
}
BENCHMARK(BM_BodyMatrixFromQuaternion);

void BM_AerodynamicAnglesFromAttitude(benchmark::State& state) {
  const openpost::Mat3 C_BG = make_C_BG({0.3, 0.4, -0.2});
  for (auto _ : state) {
    benchmark::DoNotOptimize(C_BG);
    const AerodynamicAngles a = aerodynamic_from_attitude(C_BG, 1.1, 0.3);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_AerodynamicAnglesFromAttitude);

}  // namespace
