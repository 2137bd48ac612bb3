#include "openpost/integrators/hermite_interpolant.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace openpost::integrators {

HermiteInterpolant::HermiteInterpolant(double t0, double h, std::span<const double> x0,
                                       std::span<const double> f0, std::span<const double> x1,
                                       std::span<const double> f1)
    : t0_(t0), h_(h), x0_(x0), f0_(f0), x1_(x1), f1_(f1) {
  if (f0.size() != x0.size() || x1.size() != x0.size() || f1.size() != x0.size())
    throw std::invalid_argument(fmt::format(
        "HermiteInterpolant: x0, f0, x1, f1 have {}, {}, {}, {} components; they must agree",
        x0.size(), f0.size(), x1.size(), f1.size()));
}

void HermiteInterpolant::state_at(double t, std::span<double> x) const {
  if (x.size() != x0_.size())
    throw std::invalid_argument(fmt::format(
        "HermiteInterpolant: the output has {} components, the interpolant {}", x.size(), x0_.size()));
  // Exactly 0 and 1 at the step's ends, so that they give back x0 and x1 bit for bit.
  const double theta = t == t0_ || h_ == 0.0 ? 0.0 : t == t_end() ? 1.0 : (t - t0_) / h_;
  const double u = 1.0 - theta;
  const double h00 = (1.0 + 2.0 * theta) * u * u;
  const double h01 = theta * theta * (3.0 - 2.0 * theta);
  const double h10 = h_ * theta * u * u;
  const double h11 = -h_ * theta * theta * u;
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = h00 * x0_[i] + h01 * x1_[i] + h10 * f0_[i] + h11 * f1_[i];
}

}  // namespace openpost::integrators
