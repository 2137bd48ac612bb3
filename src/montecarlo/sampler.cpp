#include "openpost/montecarlo/sampler.hpp"

#include <Eigen/Cholesky>

#include <cstdint>
#include <random>

namespace openpost::montecarlo {

namespace {

using input::Distribution;

// TNORMAL's rejection: the normal vector is drawn again at most this many times; bounds that
// keep less than about 1/1000 of the probability fail the sample instead of looping.
constexpr int kMaxTruncationDraws = 1000;

}  // namespace

Sampler::Sampler(const input::MonteDefinition& definition) : definition_(definition) {
  const std::size_t n = definition.dispersions.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Distribution d = definition.dispersions[i].distribution;
    if (d == Distribution::normal || d == Distribution::truncated_normal) normal_.push_back(i);
  }
  const auto m = static_cast<Eigen::Index>(normal_.size());
  Eigen::MatrixXd correlation(m, m);
  for (Eigen::Index a = 0; a < m; ++a)
    for (Eigen::Index b = 0; b < m; ++b)
      correlation(a, b) = definition.correlation[normal_[static_cast<std::size_t>(a)] * n + normal_[static_cast<std::size_t>(b)]];
  cholesky_ = correlation.llt().matrixL();  // positive definite: the deck reader checked
}

SampleInputs Sampler::draw(std::size_t sample) const {
  const auto index = static_cast<std::uint64_t>(sample);
  std::seed_seq seed{definition_.seed, static_cast<std::uint32_t>(index & 0xffffffffU), static_cast<std::uint32_t>(index >> 32U)};
  std::mt19937_64 generator(seed);
  SampleInputs out;
  out.values_si.resize(definition_.dispersions.size());
  // The grid point: sample / NSAMP in mixed radix, the first grid fastest.
  std::size_t point = sample / definition_.samples_per_point;
  for (std::size_t i = 0; i < definition_.dispersions.size(); ++i) {
    const input::Dispersion& d = definition_.dispersions[i];
    if (d.distribution == Distribution::grid) {
      const std::size_t k = point % d.grid_points;
      point /= d.grid_points;
      out.values_si[i] = d.min_si + (d.max_si - d.min_si) * static_cast<double>(k) / static_cast<double>(d.grid_points - 1);
    } else if (d.distribution == Distribution::uniform) {
      out.values_si[i] = std::uniform_real_distribution<double>(d.min_si, d.max_si)(generator);
    }
  }
  if (normal_.empty()) return out;
  std::normal_distribution<double> standard_normal;
  Eigen::VectorXd independent(static_cast<Eigen::Index>(normal_.size()));
  for (int attempt = 0; attempt < kMaxTruncationDraws; ++attempt) {
    for (Eigen::Index k = 0; k < independent.size(); ++k) independent(k) = standard_normal(generator);
    const Eigen::VectorXd z = cholesky_ * independent;
    bool inside = true;
    for (std::size_t k = 0; k < normal_.size(); ++k) {
      const input::Dispersion& d = definition_.dispersions[normal_[k]];
      const double value = d.nominal_si + d.sigma_si * z(static_cast<Eigen::Index>(k));
      out.values_si[normal_[k]] = value;
      if (d.distribution == Distribution::truncated_normal && (value < d.min_si || value > d.max_si)) inside = false;
    }
    if (inside) return out;
  }
  out.failure = "no TNORMAL draw fell inside DISMIN..DISMAX in 1000 tries: the bounds keep too little of the distribution";
  return out;
}

}  // namespace openpost::montecarlo
