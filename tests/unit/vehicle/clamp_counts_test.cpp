// The clamped look-ups of the vehicle's tables, collected by table name for the end-of-run report
// (clamp_counts.hpp, issue 18). Counts are by hand: each evaluation outside the breakpoints under
// OUTSIDE = 'CLAMP' (math::OutOfRange::clamp_count) is one look-up.

#include "openpost/vehicle/clamp_counts.hpp"

#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "table_specs.hpp"

namespace openpost::vehicle {
namespace {

using test_support::spec_from;

constexpr double deg = std::numbers::pi / 180.0;
constexpr VariableId kAlpha = variable_id("ALPHA");
constexpr VariableId kMach = variable_id("MACH");

math::TableSpec counted(math::TableSpec spec) {
  spec.outside = math::OutOfRange::clamp_count;  // what the deck's OUTSIDE = 'CLAMP' builds
  return spec;
}

AerodynamicsModel aerodynamics() {
  AerodynamicsSettings settings;
  settings.form = AeroForm::lift_drag;
  settings.reference_area_m2 = 1.0;
  // C_D over Mach 0 to 6 (counted), C_L over ALPHA -10 to 45 deg (counted), C_Y held silently.
  settings.drag_or_axial = {counted(spec_from<1>("CD", {"MACH"}, {{0.0, 0.8, 6.0}}, [](const auto& x) {
    return 0.05 + 0.02 * x[0];
  }))};
  settings.lift_or_normal = {counted(spec_from<1>("CL", {"ALPHA"}, {{-10.0 * deg, 45.0 * deg}}, [](const auto& x) {
    return 2.0 * x[0];
  }))};
  settings.side = {spec_from<1>("CY", {"MACH"}, {{0.0, 6.0}}, [](const auto&) { return 0.0; })};
  Diagnostics diags;
  auto model = make_aerodynamics(settings, diags);
  EXPECT_TRUE(model.has_value());
  return model.value_or(AerodynamicsModel{});
}

VariableValues at(double mach, double alpha) {
  VariableValues v;
  v[kMach] = mach;
  v[kAlpha] = alpha;
  return v;
}

TEST(ClampCounts, AerodynamicTablesCountTheirClampedLookUpsByName) {
  const AerodynamicsModel model = aerodynamics();
  // Mach 7 and -1 are outside [0, 6] (2 for CD); ALPHA 50 deg is above 45 deg (1 for CL); Mach 6
  // is on the last breakpoint, inside. CY clamps Mach 7 too, but plain CLAMP does not count.
  for (const VariableValues& v : {at(7.0, 0.0), at(3.0, 50.0 * deg), at(-1.0, 5.0 * deg), at(6.0, 0.0)}) {
    (void)model.drag_or_axial.evaluate(v);
    (void)model.lift_or_normal.evaluate(v);
    (void)model.side.evaluate(v);
  }
  EXPECT_EQ(model.drag_or_axial.evaluate(at(7.0, 0.0)), 0.05 + 0.02 * 6.0);  // the end value, held
  math::TableClampCounts counts;
  add_clamp_counts(model, counts);
  ASSERT_EQ(counts.size(), 2U);
  EXPECT_EQ(counts[0].table, "CD");
  EXPECT_EQ(counts[0].count, 3U);  // 2 in the loop, 1 in the check of the held value
  EXPECT_EQ(counts[1].table, "CL");
  EXPECT_EQ(counts[1].count, 1U);
  EXPECT_EQ(model.drag_or_axial.tables()[0].clamp_count(), 3U);
  EXPECT_EQ(model.drag_or_axial.tables()[0].name(), "CD");

  // The same table in a second phase's model: one entry, the counts summed.
  const AerodynamicsModel next_phase = aerodynamics();
  (void)next_phase.drag_or_axial.evaluate(at(10.0, 0.0));
  add_clamp_counts(next_phase, counts);
  ASSERT_EQ(counts.size(), 2U);
  EXPECT_EQ(counts[0].count, 4U);
}

TEST(ClampCounts, PropulsionHeatingAndTrimModelsAddNothingWhenNothingClamped) {
  math::TableClampCounts counts;
  add_clamp_counts(PropulsionModel{}, counts);
  add_clamp_counts(HeatingModel{}, counts);
  add_clamp_counts(TrimModel{}, counts);
  EXPECT_TRUE(counts.empty());
}

}  // namespace
}  // namespace openpost::vehicle
