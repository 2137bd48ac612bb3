// The angles printed in their ranges (docs/variables.md, "Angle ranges"): whole turns taken off an
// attitude angle or a longitude, nothing else touched.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "openpost/core/deck_variables.hpp"
#include "openpost/output/columns.hpp"

namespace openpost::output {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double printed_deg(const char* name, double deg) { return printed_value(*find_variable(name), deg * kDeg) / kDeg; }

TEST(PrintedAngles, AttitudeAnglesAndLongitudesInTheHalfOpenHalfTurn) {
  // A carried pitch polynomial after a long coast: -1915 deg = -115 deg - 5 turns.
  EXPECT_NEAR(printed_deg("PITR", -1915.0), -115.0, 1e-11);
  EXPECT_NEAR(printed_deg("PITI", 725.0), 5.0, 1e-11);
  EXPECT_NEAR(printed_deg("BNKANI", 190.0), -170.0, 1e-11);
  EXPECT_NEAR(printed_deg("LONG", -181.0), 179.0, 1e-11);
  // (-180, 180]: +180 stays, -180 prints as +180.
  EXPECT_NEAR(printed_deg("ALPHA", 180.0), 180.0, 1e-11);
  EXPECT_NEAR(printed_deg("ALPHA", -180.0), 180.0, 1e-11);
  EXPECT_EQ(printed_deg("BETA", 12.5), 12.5);
  EXPECT_TRUE(std::isnan(printed_value(*find_variable("YAWR"), std::nan(""))));
  for (VariableId v : normalized_angles()) EXPECT_EQ(printed_range(v), PrintedRange::half_turn);
}

TEST(PrintedAngles, OtherVariablesAreAsComputed) {
  EXPECT_EQ(printed_deg("AZVELI", 359.0), 359.0);  // already in [0, 360)
  EXPECT_EQ(printed_value(*find_variable("ALTITO"), 1.0e6), 1.0e6);
  EXPECT_EQ(printed_range(*find_variable("TIME")), PrintedRange::as_computed);
  // A user integral's column is a time integral, never an angle.
  EXPECT_EQ(printed_value(Column{*find_variable("PITR"), Dimension::angle, true}, 10.0), 10.0);
}

TEST(PrintedAngles, PeaksOfAnAngleAreNormalizedTheirTimesNot) {
  const VariableId max_pitch = *register_peak(PeakDefinition{.kind = PeakKind::max, .of = *find_variable("PITR"),
                                                            .since_event = std::nullopt});
  EXPECT_NEAR(printed_value(max_pitch, 400.0 * kDeg) / kDeg, 40.0, 1e-11);
  const VariableId when = *register_peak(PeakDefinition{.kind = PeakKind::time_of_max, .of = *find_variable("PITR"),
                                                       .since_event = std::nullopt});
  EXPECT_EQ(printed_value(when, 400.0), 400.0);
}

}  // namespace
}  // namespace openpost::output
