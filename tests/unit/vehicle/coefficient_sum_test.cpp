// Tests for the coefficient sums of Eqs. V-15 and V-16. The tables are filled from closed-form
// (multi)linear functions, which linear interpolation reproduces exactly, so each expected value
// is the function itself and the tolerances only cover rounding (a few ulps of values of order 1).

#include "openpost/vehicle/coefficient_sum.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "openpost/math/messages.hpp"
#include "openpost/vehicle/messages.hpp"
#include "table_specs.hpp"

namespace openpost::vehicle {
namespace {

using test_support::constant_spec;
using test_support::spec_from;
using ::testing::HasSubstr;

constexpr double deg = std::numbers::pi / 180.0;
constexpr double tol = 1e-14;  // rounding of interpolating values of order 1

constexpr VariableId kAlpha = variable_id("ALPHA");
constexpr VariableId kBeta = variable_id("BETA");
constexpr VariableId kMach = variable_id("MACH");
constexpr VariableId kAltitude = variable_id("ALTITO");

const std::vector<double> alphas{-10.0 * deg, 0.0, 5.0 * deg, 20.0 * deg, 45.0 * deg};
const std::vector<double> machs{0.0, 0.8, 1.2, 3.0, 6.0};
const std::vector<double> altitudes{0.0, 10.0e3, 30.0e3};

// The closed forms the tables are filled from (bilinear and trilinear, so interpolation is exact).
double cd0(double mach) { return 0.05 + 0.02 * mach; }
double cd_alpha(double alpha, double mach) { return 0.3 * alpha + 0.1 * alpha * mach - 0.01 * mach; }
double cd_altitude(double alpha, double mach, double h) { return 1e-6 * h * (1.0 + alpha) * (2.0 - 0.1 * mach); }

math::TableSpec cd0_spec() {
  return spec_from<1>("CD0", {"MACH"}, {machs}, [](const auto& x) { return cd0(x[0]); });
}
math::TableSpec cd_alpha_spec() {
  return spec_from<2>("CDA", {"ALPHA", "MACH"}, {alphas, machs}, [](const auto& x) { return cd_alpha(x[0], x[1]); });
}
math::TableSpec cd_altitude_spec() {
  return spec_from<3>("CDH", {"ALPHA", "MACH", "ALTITO"}, {alphas, machs, altitudes},
                      [](const auto& x) { return cd_altitude(x[0], x[1], x[2]); });
}

VariableValues flight(double alpha, double beta, double mach, double altitude) {
  VariableValues v;
  v[kAlpha] = alpha;
  v[kBeta] = beta;
  v[kMach] = mach;
  v[kAltitude] = altitude;
  return v;
}

CoefficientSum build(const std::vector<math::TableSpec>& specs) {
  Diagnostics diags;
  std::optional<CoefficientSum> sum = make_coefficient_sum("CDT", specs, diags);
  EXPECT_TRUE(diags.empty()) << (diags.empty() ? "" : format_diagnostic(diags.items().front()));
  return sum.value();
}

TEST(CoefficientSum, NoTablesIsZero) {
  const CoefficientSum sum = build({});
  EXPECT_TRUE(sum.empty());
  EXPECT_EQ(sum.evaluate(VariableValues{}), 0.0);
  EXPECT_TRUE(CoefficientSum{}.empty());
}

TEST(CoefficientSum, OneArgumentTableInterpolatesLinearly) {
  // Hand values: between M = 0.8 (0.12) and 1.2 (0.20), M = 1.0 is halfway: 0.16.
  math::TableSpec spec = constant_spec("CD_M", "MACH", 0.0);
  spec.breakpoints = {{0.0, 0.8, 1.2, 3.0}};
  spec.values = {0.10, 0.12, 0.20, 0.15};
  const CoefficientSum sum = build({spec});
  EXPECT_NEAR(sum.evaluate(flight(0.0, 0.0, 1.0, 0.0)), 0.16, tol);
  EXPECT_NEAR(sum.evaluate(flight(0.0, 0.0, 0.8, 0.0)), 0.12, tol);
  EXPECT_NEAR(sum.evaluate(flight(0.0, 0.0, 2.1, 0.0)), 0.175, tol);  // halfway from 1.2 to 3.0
  EXPECT_NEAR(sum.evaluate(flight(0.0, 0.0, 9.0, 0.0)), 0.15, tol);   // CLAMP holds the end value
  ASSERT_EQ(sum.tables().size(), 1u);
  EXPECT_EQ(sum.tables()[0].arguments, std::vector<VariableId>{kMach});
  EXPECT_FALSE(sum.tables()[0].multiplier_variable.has_value());
}

TEST(CoefficientSum, TwoAndThreeArgumentTablesReadTheirArgumentsInOrder) {
  const CoefficientSum two = build({cd_alpha_spec()});
  const CoefficientSum three = build({cd_altitude_spec()});
  ASSERT_EQ(three.tables()[0].arguments, (std::vector<VariableId>{kAlpha, kMach, kAltitude}));
  for (const double alpha : {-7.0 * deg, 3.3 * deg, 31.0 * deg})
    for (const double mach : {0.3, 1.05, 4.4})
      for (const double h : {2.5e3, 17.0e3}) {
        const VariableValues v = flight(alpha, 0.2, mach, h);
        EXPECT_NEAR(two.evaluate(v), cd_alpha(alpha, mach), tol);
        EXPECT_NEAR(three.evaluate(v), cd_altitude(alpha, mach, h), tol);
      }
}

TEST(CoefficientSum, SumsTablesTimesConstantAndVariableMultipliers) {
  // C_D = CD0(M) + 2 CDA(alpha, M) + 0.5 beta CDB(M) + CDH(alpha, M, h) beta, Eq. V-15 with two
  // constant multipliers (1 and 2), a constant times a variable, and a variable alone.
  math::TableSpec scaled = cd_alpha_spec();
  scaled.multiplier.constant = 2.0;
  math::TableSpec per_beta = spec_from<1>("CDB", {"MACH"}, {machs}, [](const auto& x) { return 0.4 - 0.05 * x[0]; });
  per_beta.multiplier = {0.5, "BETA"};
  math::TableSpec altitude_term = cd_altitude_spec();
  altitude_term.multiplier.variable = "beta";  // names ignore case
  const CoefficientSum sum = build({cd0_spec(), scaled, per_beta, altitude_term});
  ASSERT_EQ(sum.tables().size(), 4u);
  EXPECT_EQ(sum.tables()[2].multiplier_variable, kBeta);

  for (const double alpha : {-4.0 * deg, 12.0 * deg})
    for (const double beta : {-3.0 * deg, 0.0, 6.0 * deg})
      for (const double mach : {0.5, 2.2}) {
        const double h = 12.0e3;
        const double expected = cd0(mach) + 2.0 * cd_alpha(alpha, mach) + 0.5 * beta * (0.4 - 0.05 * mach) +
                                cd_altitude(alpha, mach, h) * beta;
        EXPECT_NEAR(sum.evaluate(flight(alpha, beta, mach, h)), expected, tol);
      }
}

TEST(CoefficientSum, EightTablesAreAllowed) {
  std::vector<math::TableSpec> specs;
  for (int i = 1; i <= 8; ++i) specs.push_back(constant_spec("T" + std::to_string(i), "MACH", 0.125 * i));
  EXPECT_DOUBLE_EQ(build(specs).evaluate(flight(0.0, 0.0, 0.5, 0.0)), 0.125 * 36.0);  // 0.125 (1 + ... + 8)
}

TEST(CoefficientSum, ArgumentNotYetComputedGivesNaN) {
  const CoefficientSum sum = build({cd_alpha_spec()});
  VariableValues v;  // every value NaN
  v[kMach] = 0.5;
  EXPECT_TRUE(std::isnan(sum.evaluate(v)));
}

TEST(CoefficientSum, ErrorPolicyThrowsOutOfRange) {
  math::TableSpec spec = cd0_spec();
  spec.outside = math::OutOfRange::error;
  const CoefficientSum sum = build({spec});
  try {
    (void)sum.evaluate(flight(0.0, 0.0, 7.0, 0.0));
    FAIL() << "no exception";
  } catch (const DiagnosticError& e) {
    EXPECT_EQ(e.diagnostic().id, math::messages::table_argument_out_of_range.id);
  }
}

// Diagnostics.

TEST(CoefficientSumDiagnostics, NineTablesAreTooMany) {
  std::vector<math::TableSpec> specs;
  for (int i = 1; i <= 9; ++i) specs.push_back(constant_spec("T" + std::to_string(i), "MACH", 0.1));
  specs[8].loc = {"deck.inp", 42, 3};
  Diagnostics diags;
  EXPECT_FALSE(make_coefficient_sum("CLT", specs, diags).has_value());
  ASSERT_EQ(diags.items().size(), 1u);
  const Diagnostic& d = diags.items()[0];
  EXPECT_EQ(d.id, messages::aero_too_many_tables.id);
  EXPECT_EQ(d.message, "CLT sums 9 tables; a coefficient takes at most 8");
  EXPECT_EQ(d.key_path, "CLT(9) = 'T9'");
  EXPECT_EQ(d.loc.line, 42u);
}

TEST(CoefficientSumDiagnostics, TableWithoutArgumentsIsRejected) {
  math::TableSpec spec = cd0_spec();
  spec.argument_names.clear();
  Diagnostics diags;
  EXPECT_FALSE(make_coefficient_sum("CDT", std::vector{spec}, diags).has_value());
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].id, messages::aero_table_arguments_missing.id);
  EXPECT_EQ(diags.items()[0].key_path, "CDT(1) / $TABLE 'CD0' / ARGS");
}

TEST(CoefficientSumDiagnostics, ArgumentCountDifferentFromDimensionIsOneMessage) {
  math::TableSpec spec = cd_alpha_spec();  // two breakpoint lists
  spec.argument_names = {"ALPHA"};
  Diagnostics diags;
  EXPECT_FALSE(make_coefficient_sum("CDT", std::vector{spec}, diags).has_value());
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].id, math::messages::table_argument_names_mismatch.id);
}

TEST(CoefficientSumDiagnostics, UnknownNamesGetTheNearestVariable) {
  math::TableSpec spec = cd_alpha_spec();
  spec.argument_names[1] = "MAHC";
  spec.multiplier.variable = "BETTA";
  Diagnostics diags;
  EXPECT_FALSE(make_coefficient_sum("CYT", std::vector{cd0_spec(), spec}, diags).has_value());
  ASSERT_EQ(diags.items().size(), 2u);
  const Diagnostic& argument = diags.items()[0];
  EXPECT_EQ(argument.id, messages::aero_table_argument_unknown.id);
  EXPECT_EQ(argument.message, "CYT(2): table 'CDA' takes 'MAHC', which is not a variable of the dictionary");
  EXPECT_EQ(argument.key_path, "CYT(2) / $TABLE 'CDA' / ARGS(2)");
  EXPECT_EQ(argument.suggestion, "did you mean 'MACH'?");
  const Diagnostic& multiplier = diags.items()[1];
  EXPECT_EQ(multiplier.id, messages::aero_table_multiplier_unknown.id);
  EXPECT_EQ(multiplier.key_path, "CYT(2) / $TABLE 'CDA' / MULT");
  EXPECT_EQ(multiplier.suggestion, "did you mean 'BETA'?");
}

TEST(CoefficientSumDiagnostics, EveryProblemOfEveryTableIsReported) {
  math::TableSpec unsorted = cd0_spec();
  unsorted.breakpoints[0][2] = 0.1;  // 0.0, 0.8, 0.1: not increasing
  math::TableSpec unnamed = cd_alpha_spec();
  unnamed.argument_names.clear();
  Diagnostics diags;
  EXPECT_FALSE(make_coefficient_sum("CDT", std::vector{unsorted, cd0_spec(), unnamed}, diags).has_value());
  ASSERT_EQ(diags.items().size(), 2u);
  EXPECT_EQ(diags.items()[0].id, math::messages::table_breakpoints_not_increasing.id);
  EXPECT_EQ(diags.items()[1].id, messages::aero_table_arguments_missing.id);
  EXPECT_THAT(diags.items()[1].message, HasSubstr("its 2 breakpoint lists"));
}

TEST(VehicleMessages, IdentifiersAreUnique) {
  for (std::size_t i = 0; i < messages::all_messages.size(); ++i)
    for (std::size_t j = i + 1; j < messages::all_messages.size(); ++j)
      EXPECT_NE(messages::all_messages[i].id, messages::all_messages[j].id);
}

}  // namespace
}  // namespace openpost::vehicle
