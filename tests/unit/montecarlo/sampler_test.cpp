// The draws of sampler.hpp. The statistical checks use n = 20 000 draws and tolerances of about
// 4 standard errors (a false failure about once in 30 000 runs; the draws are fixed by the seed,
// so a test that passes passes always).
#include "openpost/montecarlo/sampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace openpost::montecarlo {
namespace {

using input::Distribution;

input::Dispersion dispersion(Distribution d, double nominal, double sigma, double lo, double hi, std::size_t points = 0) {
  input::Dispersion x;
  x.distribution = d;
  x.nominal_si = nominal;
  x.sigma_si = sigma;
  x.min_si = lo;
  x.max_si = hi;
  x.grid_points = points;
  return x;
}

input::MonteDefinition definition(std::vector<input::Dispersion> dispersions, double correlation = 0.0) {
  input::MonteDefinition m;
  m.seed = 42;
  m.samples_per_point = 20000;
  m.dispersions = std::move(dispersions);
  const std::size_t n = m.dispersions.size();
  m.correlation.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) m.correlation[i * n + i] = 1.0;
  if (n >= 2) m.correlation[1] = m.correlation[n] = correlation;
  return m;
}

TEST(Sampler, ASampleIsAFunctionOfTheSeedAndItsNumberOnly) {
  const input::MonteDefinition m = definition({dispersion(Distribution::normal, 10.0, 2.0, 0, 0),
                                               dispersion(Distribution::uniform, 0.0, 0.0, -1.0, 1.0)});
  const Sampler sampler(m);
  const std::vector<double> seventh = sampler.draw(7).values_si;
  (void)sampler.draw(3);  // whatever was drawn before
  EXPECT_EQ(sampler.draw(7).values_si, seventh);
  EXPECT_NE(sampler.draw(8).values_si, seventh);
  input::MonteDefinition other = m;
  other.seed = 43;
  EXPECT_NE(Sampler(other).draw(7).values_si, seventh);
}

TEST(Sampler, CorrelatedNormalsHaveTheirMeansSigmasAndCorrelation) {
  const input::MonteDefinition m = definition({dispersion(Distribution::normal, 10.0, 2.0, 0, 0),
                                               dispersion(Distribution::normal, -5.0, 0.5, 0, 0)}, 0.6);
  const Sampler sampler(m);
  const std::size_t n = 20000;
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<double> v = sampler.draw(i).values_si;
    sa += v[0], sb += v[1], saa += v[0] * v[0], sbb += v[1] * v[1], sab += v[0] * v[1];
  }
  const double N = static_cast<double>(n);
  const double ma = sa / N, mb = sb / N;
  const double va = saa / N - ma * ma, vb = sbb / N - mb * mb, cab = sab / N - ma * mb;
  EXPECT_NEAR(ma, 10.0, 4.0 * 2.0 / std::sqrt(N));
  EXPECT_NEAR(mb, -5.0, 4.0 * 0.5 / std::sqrt(N));
  EXPECT_NEAR(std::sqrt(va), 2.0, 4.0 * 2.0 / std::sqrt(2.0 * N));
  EXPECT_NEAR(std::sqrt(vb), 0.5, 4.0 * 0.5 / std::sqrt(2.0 * N));
  EXPECT_NEAR(cab / std::sqrt(va * vb), 0.6, 4.0 * (1.0 - 0.36) / std::sqrt(N));  // se of r: (1 - r^2) / sqrt(n)
}

TEST(Sampler, UniformAndTruncatedDrawsStayInTheirRange) {
  const input::MonteDefinition m = definition({dispersion(Distribution::uniform, 0.0, 0.0, 2.0, 3.0),
                                               dispersion(Distribution::truncated_normal, 0.0, 1.0, -0.5, 2.0)});
  const Sampler sampler(m);
  double sum = 0.0;
  for (std::size_t i = 0; i < 20000; ++i) {
    const SampleInputs s = sampler.draw(i);
    ASSERT_FALSE(s.failure);
    EXPECT_GE(s.values_si[0], 2.0);
    EXPECT_LT(s.values_si[0], 3.0);
    EXPECT_GE(s.values_si[1], -0.5);
    EXPECT_LE(s.values_si[1], 2.0);
    sum += s.values_si[0];
  }
  EXPECT_NEAR(sum / 20000.0, 2.5, 4.0 * (1.0 / std::sqrt(12.0)) / std::sqrt(20000.0));
}

TEST(Sampler, TruncationBoundsThatHoldNothingFailTheSampleInsteadOfLooping) {
  const input::MonteDefinition m = definition({dispersion(Distribution::truncated_normal, 0.0, 1.0, 10.0, 11.0)});
  const SampleInputs s = Sampler(m).draw(0);
  ASSERT_TRUE(s.failure);
  EXPECT_NE(s.failure->find("TNORMAL"), std::string::npos);
}

TEST(Sampler, GridsMakeTheirProductTheFirstVaryingFastest) {
  input::MonteDefinition m = definition({dispersion(Distribution::grid, 0.0, 0.0, 0.0, 1.0, 3),
                                         dispersion(Distribution::grid, 0.0, 0.0, 10.0, 20.0, 2)});
  m.samples_per_point = 2;  // two samples at each point
  ASSERT_EQ(m.sample_count(), 12u);
  const Sampler sampler(m);
  const std::vector<std::vector<double>> expected = {{0.0, 10.0}, {0.0, 10.0}, {0.5, 10.0}, {0.5, 10.0},
                                                     {1.0, 10.0}, {1.0, 10.0}, {0.0, 20.0}, {0.0, 20.0},
                                                     {0.5, 20.0}, {0.5, 20.0}, {1.0, 20.0}, {1.0, 20.0}};
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(sampler.draw(i).values_si, expected[i]) << "sample " << i;
}

}  // namespace
}  // namespace openpost::montecarlo
