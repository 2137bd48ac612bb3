// The four angle laws of angular steering (manual Eqs. V-62 to V-65), each against its formula.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "openpost/guidance/channel_law.hpp"
#include "openpost/math/table.hpp"

namespace openpost::guidance {
namespace {

TEST(PolynomialLaw, IsTheCubicOfItsArgument) {
  // Eq. V-62 at y = 2.5: 0.1 + 0.2 y - 0.03 y^2 + 0.004 y^3 = 0.1 + 0.5 - 0.1875 + 0.0625 = 0.475.
  // Horner's form rounds differently from the sum: a few ulps of 0.5 (1e-15).
  VariableValues values;
  values[variable_id("VELI")] = 2.5;
  const PolynomialLaw law{.argument = variable_id("VELI"), .coefficients = {0.1, 0.2, -0.03, 0.004}};
  EXPECT_NEAR(commanded_angle(law, values), 0.475, 1e-15);
  EXPECT_EQ(variables_read(law), std::vector<VariableId>{variable_id("VELI")});
}

TEST(TableLaw, InterpolatesItsTableTimesTheMultiplier) {
  // Linear between (2, 0.1) and (4, 0.3) at MACH 3.5: 0.25; MULT 2 and the variable DYNP = 0.5
  // multiply it: 0.25. Linear interpolation of these values is exact to an ulp.
  math::TableSpec spec;
  spec.name = "ALPHA_OF_MACH";
  spec.breakpoints = {{2.0, 4.0}};
  spec.values = {0.1, 0.3};
  spec.multiplier.constant = 2.0;
  spec.multiplier.variable = "DYNP";
  VariableValues values;
  values[variable_id("MACH")] = 3.5;
  values[variable_id("DYNP")] = 0.5;
  const TableLaw law{.table = math::VariableTable{.table = math::Table1D::from_spec(spec),
                                                 .arguments = {variable_id("MACH")},
                                                 .multiplier_variable = variable_id("DYNP")}};
  EXPECT_NEAR(commanded_angle(law, values), 0.25, 1e-16);
  EXPECT_EQ(variables_read(law).size(), 2u);
}

TEST(TableLaw, CountsItsClampedLookUpsForTheRunsReport) {
  // MACH 5 and 1 are outside [2, 4] under OUTSIDE = 'CLAMP': 2 look-ups counted, under the NAME
  // (issue 18); a polynomial law has no table and adds nothing.
  math::TableSpec spec;
  spec.name = "ALPHA_OF_MACH";
  spec.breakpoints = {{2.0, 4.0}};
  spec.values = {0.1, 0.3};
  spec.outside = math::OutOfRange::clamp_count;
  const ChannelLaw law = TableLaw{.table = math::VariableTable{.table = math::Table1D::from_spec(spec),
                                                              .arguments = {variable_id("MACH")},
                                                              .multiplier_variable = std::nullopt}};
  VariableValues values;
  for (const double mach : {5.0, 3.0, 1.0}) {
    values[variable_id("MACH")] = mach;
    (void)commanded_angle(law, values);
  }
  EXPECT_EQ(commanded_angle(law, values), 0.1);  // held at X(1) = 2: a third clamped look-up
  math::TableClampCounts counts;
  add_clamp_counts(law, counts);
  add_clamp_counts(ChannelLaw{PolynomialLaw{}}, counts);
  ASSERT_EQ(counts.size(), 1u);
  EXPECT_EQ(counts[0].table, "ALPHA_OF_MACH");
  EXPECT_EQ(counts[0].count, 3u);
}

TEST(PiecewiseLinearLaw, GoesFromItsStartAngleToItsValueAtTheEvent) {
  // Eq. V-64 from 0.2 rad at VELI = 100 to -0.4 rad at VELI = 400: exact at both ends, the mean
  // half-way, and linear beyond (to rounding of one multiply-add).
  const PiecewiseLinearLaw law{.argument = variable_id("VELI"), .start_argument = 100.0, .start_angle_rad = 0.2,
                               .end_argument = 400.0, .end_angle_rad = -0.4};
  VariableValues values;
  for (const auto& [v, expected] : {std::pair{100.0, 0.2}, {250.0, -0.1}, {400.0, -0.4}, {500.0, -0.6}}) {
    values[variable_id("VELI")] = v;
    EXPECT_NEAR(commanded_angle(law, values), expected, 1e-15) << v;
  }
}

TEST(FeedbackLaw, ClosedLoopConvergesAsItsClosedForm) {
  // Eq. V-65 steering a first-order plant whose state F has the rate theta (dF/dt = theta):
  // theta = c1 + K_D (F - F_d) with K_D = -k gives F(t) = F_d + c1/k + (F0 - F_d - c1/k) e^(-k t).
  // RK4 with h = 0.01 s on k = 0.5/s has a local error ~ (k h)^5 / 120 = 3e-13 per step: after 1000
  // steps the error is below 1e-11 of the 1-unit transient.
  const double k = 0.5, c1 = 0.1, desired = 2.0, F0 = 5.0;
  const FeedbackLaw law{.nominal_rad = c1, .function = variable_id("ALTITO"), .function_rate = std::nullopt,
                        .desired = desired, .desired_rate = 0.0, .displacement_gain = -k, .rate_gain = 0.0};
  VariableValues values;
  const auto rate = [&](double F) {
    values[variable_id("ALTITO")] = F;
    return commanded_angle(law, values);
  };
  double F = F0;
  const double h = 0.01;
  for (int i = 0; i < 1000; ++i) {
    const double k1 = rate(F), k2 = rate(F + 0.5 * h * k1), k3 = rate(F + 0.5 * h * k2), k4 = rate(F + h * k3);
    F += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  const double t = 10.0;
  EXPECT_NEAR(F, desired + c1 / k + (F0 - desired - c1 / k) * std::exp(-k * t), 1e-11);
}

TEST(FeedbackLaw, RateTermUsesTheNamedRateVariable) {
  // 0.05 + 0.01 (120 - 100) + 0.2 (-3 - 0) = 0.05 + 0.2 - 0.6 = -0.35.
  const FeedbackLaw law{.nominal_rad = 0.05, .function = variable_id("ALTITO"), .function_rate = variable_id("WR"),
                        .desired = 100.0, .desired_rate = 0.0, .displacement_gain = 0.01, .rate_gain = 0.2};
  VariableValues values;
  values[variable_id("ALTITO")] = 120.0;
  values[variable_id("WR")] = -3.0;
  EXPECT_NEAR(commanded_angle(law, values), -0.35, 1e-15);
}

}  // namespace
}  // namespace openpost::guidance
