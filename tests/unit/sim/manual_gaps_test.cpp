// Issue 25's last gaps of the manual, flown from decks: the inertial aerodynamic angles (Fig.
// III-8) as outputs and as a steering set, the launch frame at a geocentric latitude (p. III-3),
// the symbol list's outputs that had no variable (HT, U V W, UA VA WA, UB VB WB, AZWT, AHORIZ AVERT,
// RASGM, TRKHTi, DV, the frame matrices element by element) and angles carried unwrapped by the
// steering. Every expected value is a closed form of the manual's definitions, computed here from
// other outputs of the same row.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "fly_deck.hpp"
#include "openpost/math/frames.hpp"

namespace openpost::sim {
namespace {

using test::at_event;
using test::fly_text;

constexpr double kDegree = std::numbers::pi / 180.0;

// A vacuum coast over a sphere turning at OMEGA (the Earth's rate unless given), then an event at
// TIME = 10 s.
constexpr double kGapsOmega_deg_s = 0.0041780741;
std::string gaps_coast(const std::string& omega = "0.0041780741", const std::string& fesn = "2") {
  return fmt::format(R"(
  PLANET = 'SPHERE', OMEGA = {}, GRAV = 'POINT', ATMOS = 'NONE',
  GDLAT = 28.5, LONG = -80.6, ALTITO = 100000.0, VELR = 2000.0, GAMMAR = 10.0, AZVELR = 90.0,
  WGTSG = 1000.0, DT = 0.5, FESN = {},
)", omega, fesn);
}
const std::string kGapsCoast = gaps_coast();
const std::string kGapsEvent2 = "$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 10.0 $END\n";

Vec3 triple(const FlightResult& r, std::size_t k, const char* x, const char* y, const char* z) {
  return {at_event(r, k, x), at_event(r, k, y), at_event(r, k, z)};
}

Mat3 matrix_at(const FlightResult& r, std::size_t k, const std::string& name) {
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = at_event(r, k, name + std::to_string(i + 1) + std::to_string(j + 1));
  return m;
}

// [GA] of the inertial velocity (Eq. III-8 with GAMMAI and AZVELI) times [IG] at the position.
Mat3 inertial_velocity_frame(const FlightResult& r, std::size_t k) {
  return math::make_C_AG(at_event(r, k, "AZVELI"), at_event(r, k, "GAMMAI")) *
         math::make_C_GI(triple(r, k, "XI", "YI", "ZI"));
}

TEST(InertialAerodynamicAngles, ZeroAnglesPutTheBodyAxisAlongTheInertialVelocity) {
  const FlightResult r = fly_text("$GENDAT" + kGapsCoast + "STEER = 'AEROI', $END\n" + kGapsEvent2);
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  for (std::size_t k = 0; k < 2; ++k) {
    const Vec3 x_B = matrix_at(r, k, "IB").row(0).transpose();
    const Vec3 u_v = triple(r, k, "VXI", "VYI", "VZI") / at_event(r, k, "VELI");
    EXPECT_LT((x_B - u_v).norm(), 1e-14) << k;
    // The relative wind is not the inertial velocity over a rotating planet: ALPHA, BETA are not 0.
    EXPECT_GT(std::hypot(at_event(r, k, "ALPHA"), at_event(r, k, "BETA")), 1e-3) << k;
  }
}

TEST(InertialAerodynamicAngles, SteeredAnglesGiveEqIII9AboutTheInertialVelocity) {
  const FlightResult r =
      fly_text("$GENDAT" + kGapsCoast + "STEER = 'AEROI', ALPHAI = 10.0, BETAI = -4.0, BNKANI = 30.0, $END\n" +
               kGapsEvent2);
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  const Mat3 C_BA = math::make_C_BA({.bank_rad = 30.0 * kDegree, .sideslip_rad = -4.0 * kDegree,
                                     .attack_rad = 10.0 * kDegree});
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_LT((matrix_at(r, k, "IB") - C_BA * inertial_velocity_frame(r, k)).norm(), 1e-13) << k;
    EXPECT_DOUBLE_EQ(at_event(r, k, "ALPHAI"), 10.0 * kDegree);
    EXPECT_DOUBLE_EQ(at_event(r, k, "BETAI"), -4.0 * kDegree);
    EXPECT_DOUBLE_EQ(at_event(r, k, "BNKANI"), 30.0 * kDegree);
  }
}

TEST(InertialAerodynamicAngles, OutputsOfAnotherSetAreTheExactInverse) {
  // Relative Euler steering; ALPHAI BETAI BNKANI are extracted from [IB] and rebuild it by Eq.
  // III-9 about the inertial velocity; a second flight steered by them flies the same attitude.
  const FlightResult r = fly_text("$GENDAT" + kGapsCoast +
                                  "STEER = 'RELATIVE', YAWPC = 70.0, PITPC = 25.0, ROLPC = -15.0, "
                                  "PRNT = 'ALPHAI', 'BETAI', 'BNKANI', $END\n" + kGapsEvent2);
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  const math::AerodynamicAngles a{.bank_rad = at_event(r, 1, "BNKANI"), .sideslip_rad = at_event(r, 1, "BETAI"),
                                  .attack_rad = at_event(r, 1, "ALPHAI")};
  EXPECT_LT((matrix_at(r, 1, "IB") - math::make_C_BA(a) * inertial_velocity_frame(r, 1)).norm(), 1e-13);
  EXPECT_GT(std::abs(a.attack_rad), 1e-2);
  const std::string held = fmt::format("STEER = 'AEROI', ALPHAI = {:.17g}, BETAI = {:.17g}, BNKANI = {:.17g}, $END\n",
                                       a.attack_rad / kDegree, a.sideslip_rad / kDegree, a.bank_rad / kDegree);
  const FlightResult again = fly_text("$GENDAT" + kGapsCoast + held + kGapsEvent2);
  ASSERT_EQ(again.end, FlightEnd::final_event) << again.reason;
  EXPECT_LT((matrix_at(again, 1, "IB") - matrix_at(r, 1, "IB")).norm(), 1e-12);
}

TEST(InertialAerodynamicAngles, EqualTheAerodynamicAnglesWithoutRotationOrWind) {
  // OMEGA = 0 and no wind: V_A = V_I, so the two sets are the same angles.
  const FlightResult r = fly_text("$GENDAT" + gaps_coast("0.0") +
                                  "STEER = 'INERTIAL', PITPC = 60.0, -1.0, YAWPC = 5.0, ROLPC = 20.0, "
                                  "PRNT = 'ALPHA', 'BETA', 'BNKANG', 'ALPHAI', 'BETAI', 'BNKANI', $END\n" + kGapsEvent2);
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  EXPECT_NEAR(at_event(r, 1, "ALPHAI"), at_event(r, 1, "ALPHA"), 1e-12);
  EXPECT_NEAR(at_event(r, 1, "BETAI"), at_event(r, 1, "BETA"), 1e-12);
  EXPECT_NEAR(at_event(r, 1, "BNKANI"), at_event(r, 1, "BNKANG"), 1e-12);
}

TEST(InertialAerodynamicAngles, ASwitchToThemCarriesTheAttitude) {
  // Relative-wind steering to t = 10 s, then STEER = 'AEROI' with no constant: the carried
  // constants are ALPHAI BETAI BNKANI at the event, so [IB] does not jump and the angles hold.
  const FlightResult r = fly_text("$GENDAT" + gaps_coast("0.0041780741", "3") +
                                  "ALPHA = 20.0, BETA = 3.0, BNKANG = -40.0, PRNT = 'ALPHAI', $END\n" + kGapsEvent2 +
                                  "$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 20.0 $END\n");
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  const FlightResult switched = fly_text("$GENDAT" + gaps_coast("0.0041780741", "3") +
                                         "ALPHA = 20.0, BETA = 3.0, BNKANG = -40.0, $END\n"
                                         "$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 10.0, STEER = 'AEROI' $END\n"
                                         "$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 20.0 $END\n");
  ASSERT_EQ(switched.end, FlightEnd::final_event) << switched.reason;
  EXPECT_GT(std::abs(at_event(r, 1, "ALPHAI") - 20.0 * kDegree), 1e-4);  // not the relative angle
  for (const char* name : {"ALPHAI", "BETAI", "BNKANI"}) {
    EXPECT_NEAR(at_event(switched, 1, name), at_event(r, 1, name), 1e-13) << name;
    EXPECT_NEAR(at_event(switched, 2, name), at_event(r, 1, name), 1e-13) << name;
  }
}

TEST(InertialAerodynamicAngles, AConstantNotSteeredIsADeckError) {
  const std::optional<Diagnostic> error = test::deck_error(
      test::read_test_deck("$GENDAT" + kGapsCoast + "STEER = 'AERO', ALPHAI = 3.0, $END\n" + kGapsEvent2));
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(format_diagnostic(*error).find("ALPHAI"), std::string::npos) << format_diagnostic(*error);
}

// The launch frame over an oblate Earth (Fisher 1960) at 28.5 deg geodetic latitude.
const std::string kLaunchSite = R"(
  PLANET = 'FISHER1960', GRAV = 'J2', ATMOS = 'NONE',
  GDLAT = 28.5, LONG = -80.6, ALTITO = 1000.0, VELR = 0.0, WGTSG = 1000.0, DT = 0.5, FESN = 2,
  PRNT = 'IL11', 'IL12', 'IL13', 'GCLAT', 'LB11', 'LB12', 'LB13',
)";

TEST(LaunchFrame, GeodeticLatitudePutsXAlongTheNormal) {
  const FlightResult r = fly_text("$GENDAT" + kLaunchSite + "$END\n" + kGapsEvent2);
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  const double lat = 28.5 * kDegree, lon = -80.6 * kDegree;
  const Vec3 normal(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  EXPECT_LT((matrix_at(r, 0, "IL").row(0).transpose() - normal).norm(), 1e-14);
  EXPECT_LT((matrix_at(r, 0, "IL") - math::make_C_LI(lat, lon, 0.0)).norm(), 1e-14);
}

TEST(LaunchFrame, GeocentricLatitudePutsXAlongTheRadius) {
  const FlightResult r = fly_text("$GENDAT" + kLaunchSite + "LATLTP = 'GEOCENTRIC', AZL = 90.0, $END\n" + kGapsEvent2);
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  const Vec3 r0 = triple(r, 0, "XI", "YI", "ZI");
  const Mat3 C_LI = matrix_at(r, 0, "IL");
  EXPECT_LT((C_LI.row(0).transpose() - r0.normalized()).norm(), 1e-14);
  // Eq. III-2 at the geocentric latitude: z_L East (AZL = 90 deg), y_L = z_L x x_L.
  EXPECT_LT((C_LI - math::make_C_LI(at_event(r, 0, "GCLAT"), -80.6 * kDegree, 90.0 * kDegree)).norm(), 1e-14);
  EXPECT_NEAR(C_LI.row(2).dot(Vec3(-std::sin(-80.6 * kDegree), std::cos(-80.6 * kDegree), 0.0)), 1.0, 1e-14);
  // The geodetic and geocentric verticals, both in the launch meridian, differ by GDLAT - GCLAT.
  const double lat = 28.5 * kDegree, lon = -80.6 * kDegree;
  const Vec3 normal(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  const Vec3 x_L = C_LI.row(0).transpose();
  EXPECT_NEAR(std::atan2(x_L.cross(normal).norm(), x_L.dot(normal)),
              lat - at_event(r, 0, "GCLAT"), 1e-12);
  EXPECT_GT(lat - at_event(r, 0, "GCLAT"), 1e-3);
}

TEST(LaunchFrame, GivenGeocentricLatitudeIsEqIII2AtThatLatitude) {
  const FlightResult r = fly_text("$GENDAT" + kLaunchSite +
                                  "LATLTP = 'GEOCENTRIC', LATL = 30.0, LONL = -80.0, AZL = 45.0, "
                                  "STEER = 'INERTIAL', PITPC = 90.0, $END\n" + kGapsEvent2);
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  EXPECT_LT((matrix_at(r, 1, "IL") - math::make_C_LI(30.0 * kDegree, -80.0 * kDegree, 45.0 * kDegree)).norm(), 1e-15);
  // Pitch 90 deg, no roll or yaw: [LB] = Eq. III-5 at those angles, x_B along x_L.
  EXPECT_LT((matrix_at(r, 1, "LB") - math::make_C_BL({.roll_rad = 0.0, .yaw_rad = 0.0, .pitch_rad = 90.0 * kDegree}))
                .norm(),
            1e-14);
}

TEST(DictionaryGaps, VelocitiesInTheGeographicAndBodyFrames) {
  // ALPHA = 10, BETA = 5 deg in a wind of 30 m/s North, 40 East, 5 up: U V W are V_I in G, UA VA WA
  // are UR VR WR less the wind, UB VB WB are V_A along the first column of [AB] (Eq. III-9).
  const FlightResult r = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'US1976',
  GDLAT = 10.0, LONG = 20.0, ALTITO = 10000.0, VELR = 200.0, GAMMAR = 5.0, AZVELR = 30.0,
  WGTSG = 1000.0, DT = 0.1, FESN = 2, ALPHA = 10.0, BETA = 5.0,
  WINDN = 'WN', WINDE = 'WE', WINDD = 'WD',
  PRNT = 'U', 'V', 'W', 'UA', 'VA', 'WA', 'UB', 'VB', 'WB', 'AZWT', 'HT', 'GAMMAI', 'AZVELI',
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 3.0 $END
$TABLE NAME = 'WN', ARGS = 'ALTITO', X = 0.0, 2.0E4, F = 30.0, 30.0 $END
$TABLE NAME = 'WE', ARGS = 'ALTITO', X = 0.0, 2.0E4, F = 40.0, 40.0 $END
$TABLE NAME = 'WD', ARGS = 'ALTITO', X = 0.0, 2.0E4, F = -5.0, -5.0 $END
)");
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  for (std::size_t k = 0; k < 2; ++k) {
    const Vec3 v_G = triple(r, k, "U", "V", "W");
    const double speed = at_event(r, k, "VELI");
    EXPECT_NEAR(v_G.norm(), speed, 1e-9);
    EXPECT_NEAR(-v_G.z() / speed, std::sin(at_event(r, k, "GAMMAI")), 1e-13);
    EXPECT_NEAR(std::atan2(v_G.y(), v_G.x()), at_event(r, k, "AZVELI"), 1e-13);
    const Vec3 v_air_G = triple(r, k, "UA", "VA", "WA");
    EXPECT_LT((v_air_G - (triple(r, k, "UR", "VR", "WR") - Vec3(30.0, 40.0, -5.0))).norm(), 1e-9);
    const double va = at_event(r, k, "VELA");
    EXPECT_NEAR(v_air_G.norm(), va, 1e-9);
    const double ca = std::cos(10.0 * kDegree), sa = std::sin(10.0 * kDegree);
    const double cb = std::cos(5.0 * kDegree), sb = std::sin(5.0 * kDegree);
    EXPECT_LT((triple(r, k, "UB", "VB", "WB") - va * Vec3(ca * cb, sb, sa * cb)).norm(), 1e-9);
    EXPECT_NEAR(at_event(r, k, "AZWT"), std::atan2(40.0, 30.0), 1e-15);  // 53.13 deg
    // Eq. IV-6, R_A = (RE + RP)/2 = RE on the sphere.
    const double h = at_event(r, k, "ALTITO"), R = 6371007.1809;  // SPHERE's radius
    EXPECT_NEAR(at_event(r, k, "HT"), R * h / (R + h), 1e-8);
  }
}

TEST(DictionaryGaps, HorizontalAndVerticalSensedAcceleration) {
  // NESC case 6's drag-only sphere after 20 s: the sensed acceleration is the drag's, its
  // components along the radius and across it make up ASM.
  const FlightResult r = fly_text(R"($GENDAT
  UNITS = 'ENGLISH', PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'US1976',
  GDLAT = 30.0, LONG = 0.0, ALTITO = 30000.0, VELR = 300.0, GAMMAR = -20.0, AZVELR = 45.0,
  WGTSG = 32.174049, SREF = 0.1963495, AERO = 'LIFTDRAG', CDT = 'CD', FESN = 2,
  PRNT = 'AHORIZ', 'AVERT', 'ASM', 'ASXI', 'ASYI', 'ASZI', 'GCRAD',
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 20.0 $END
$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 10.0, F = 0.1, 0.1 $END
)");
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  for (std::size_t k = 0; k < 2; ++k) {
    const Vec3 a = triple(r, k, "ASXI", "ASYI", "ASZI");
    const Vec3 u_r = triple(r, k, "XI", "YI", "ZI") / at_event(r, k, "GCRAD");
    const double h = at_event(r, k, "AHORIZ"), v = at_event(r, k, "AVERT"), m = at_event(r, k, "ASM");
    EXPECT_GT(m, 0.1);
    EXPECT_NEAR(h * h + v * v, m * m, 1e-12 * m * m);
    EXPECT_NEAR(v, a.dot(u_r), 1e-12 * m);
    EXPECT_GE(h, 0.0);
    EXPECT_GT(v, 0.0) << "drag on a descent pushes up";
  }
}

TEST(DictionaryGaps, RightAscensionOfGreenwichAndStationHeights) {
  // GHA = 30 deg at t = 0: RASGM = 30 deg + OMEGA t (Eq. III-12); the vehicle's right ascension in
  // the vernal-equinox frame is RASGM + LONG. Station 2 only: TRKHT2 is its TRKHT(2), TRKHT1 NaN.
  const FlightResult r = fly_text("$GENDAT" + kGapsCoast + R"(
  GHA = 30.0, TKLAT(2) = 10.0, TKLON(2) = -70.0, TRKHT(2) = 1500.0,
  PRNT = 'RASGM', 'XVE', 'YVE', 'TRKHT1', 'TRKHT2', 'DV',
$END
)" + kGapsEvent2);
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  const double omega = kGapsOmega_deg_s * kDegree;
  for (std::size_t k = 0; k < 2; ++k) {
    const double t = at_event(r, k, "TIME");
    EXPECT_NEAR(at_event(r, k, "RASGM"), 30.0 * kDegree + omega * t, 1e-9);
    const double ra = std::atan2(at_event(r, k, "YVE"), at_event(r, k, "XVE"));
    EXPECT_NEAR(std::remainder(ra - at_event(r, k, "RASGM") - at_event(r, k, "LONG"), 2.0 * std::numbers::pi), 0.0,
                1e-12);
    EXPECT_TRUE(std::isnan(at_event(r, k, "TRKHT1")));
    EXPECT_DOUBLE_EQ(at_event(r, k, "TRKHT2"), 1500.0);
  }
}

TEST(DictionaryGaps, DvIsTheImpulseOfTheEvent) {
  EXPECT_EQ(find_variable("DV"), find_variable("DVIMP"));
  const FlightResult r = fly_text("$GENDAT" + gaps_coast("0.0041780741", "3") + R"(PRNT = 'DV', $END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0, DELV = 100.0, ISPDV = 300.0 $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 2.0 $END
)");
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  EXPECT_DOUBLE_EQ(at_event(r, 0, "DV"), 0.0);
  EXPECT_DOUBLE_EQ(at_event(r, 1, "DV"), 100.0);
}

TEST(DictionaryGaps, FrameMatricesAreTheirDefinitions) {
  const FlightResult r = fly_text("$GENDAT" + kGapsCoast + R"(
  STEER = 'INERTIAL', ROLPC = 10.0, YAWPC = -20.0, PITPC = 70.0, -0.5,
  PRNT = 'IG11', 'IP11', 'GA11', 'LB11', 'RB11',
$END
)" + kGapsEvent2);
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  const double omega = kGapsOmega_deg_s * kDegree;
  for (std::size_t k = 0; k < 2; ++k) {
    const double t = at_event(r, k, "TIME");
    const Vec3 r_I = triple(r, k, "XI", "YI", "ZI");
    // [IG], Eq. III-6: z_G down the radius, x_G North.
    const Mat3 C_GI = matrix_at(r, k, "IG");
    EXPECT_LT((C_GI - math::make_C_GI(at_event(r, k, "GCLAT"), at_event(r, k, "LONGI"))).norm(), 1e-14);
    EXPECT_LT((C_GI.row(2).transpose() + r_I.normalized()).norm(), 1e-14);
    // [IP], Eq. III-10, takes r_I to the planet-fixed position at GCLAT, LONG.
    const double lat = at_event(r, k, "GCLAT"), lon = at_event(r, k, "LONG");
    const Vec3 r_P = r_I.norm() * Vec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
    EXPECT_LT((matrix_at(r, k, "IP") * r_I - r_P).norm(), 1e-7);
    EXPECT_NEAR(at_event(r, k, "IP11"), std::cos(omega * t), 1e-15);
    EXPECT_NEAR(at_event(r, k, "IP12"), std::sin(omega * t), 1e-15);
    // [GA], Eq. III-8, of the relative velocity (no atmosphere, no wind: V_A = V_R).
    EXPECT_LT((matrix_at(r, k, "GA") - math::make_C_AG(at_event(r, k, "AZVELA"), at_event(r, k, "GAMMAA"))).norm(),
              1e-13);
    // [LB], Eq. III-5, at the steered inertial Euler angles; [IB] = [LB][IL].
    const math::InertialEulerAngles e{.roll_rad = 10.0 * kDegree, .yaw_rad = -20.0 * kDegree,
                                      .pitch_rad = (70.0 - 0.5 * t) * kDegree};
    EXPECT_LT((matrix_at(r, k, "LB") - math::make_C_BL(e)).norm(), 1e-13);
    EXPECT_LT((matrix_at(r, k, "LB") * matrix_at(r, k, "IL") - matrix_at(r, k, "IB")).norm(), 1e-14);
    Mat3 C_BR;
    C_BR << -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0;
    EXPECT_EQ(matrix_at(r, k, "RB"), C_BR);
  }
}

TEST(UnwrappedSteeringAngles, CriterionAndCarriedLawSeeTheContinuousAngle) {
  // PITI = 90 - t deg for 2005 s: the value the flight keeps is -1915 deg, an event on PITI =
  // -1000 deg occurs at t = 1090 s, and the next phase's carried law continues from it.
  const FlightResult r = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE',
  GDLAT = 0.0, LONG = 0.0, ALTITO = 300000.0, VELR = 7000.0, GAMMAR = 0.0, AZVELR = 90.0,
  WGTSG = 1000.0, DT = 5.0, FESN = 3, STEER = 'INERTIAL', PITPC = 90.0, -1.0, PITPCV = 'TIME',
$END
$GENDAT EVENT = 2, CRITR = 'PITI', VALUE = -1000.0, PITPC(2) = -1.0, PITPCV = 'TDURP' $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 2005.0 $END
)");
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  EXPECT_NEAR(at_event(r, 1, "TIME"), 1090.0, 1e-3);
  EXPECT_NEAR(at_event(r, 1, "PITI"), -1000.0 * kDegree, 1e-3 * kDegree);
  EXPECT_NEAR(at_event(r, 2, "PITI"), -1915.0 * kDegree, 1e-9);
}

}  // namespace
}  // namespace openpost::sim
