#pragma once
// The dictionary variables the equations of motion and the auxiliary calculations write, by id
// (resolved at compile time: a misspelt name does not compile).

#include <array>
#include <cstddef>

#include "openpost/core/linear_algebra.hpp"
#include "openpost/core/variable_values.hpp"

namespace openpost::dynamics::variable_groups {

using Triple = std::array<VariableId, 3>;

inline constexpr VariableId kTime = variable_id("TIME");
inline constexpr VariableId kPhaseTime = variable_id("TDURP");
inline constexpr Triple kPosition{variable_id("XI"), variable_id("YI"), variable_id("ZI")};
inline constexpr VariableId kRadius = variable_id("GCRAD");
inline constexpr VariableId kSurfaceRadius = variable_id("RS");
inline constexpr VariableId kAltitude = variable_id("ALTITO");
inline constexpr Triple kVelocity{variable_id("VXI"), variable_id("VYI"), variable_id("VZI")};
inline constexpr VariableId kInertialSpeed = variable_id("VELI");
inline constexpr Triple kRelativeVelocity{variable_id("VRXI"), variable_id("VRYI"), variable_id("VRZI")};
inline constexpr Triple kRelativeVelocityG{variable_id("UR"), variable_id("VR"), variable_id("WR")};
inline constexpr Triple kInertialVelocityG{variable_id("U"), variable_id("V"), variable_id("W")};
inline constexpr Triple kAirVelocityG{variable_id("UA"), variable_id("VA"), variable_id("WA")};
inline constexpr Triple kAirVelocityB{variable_id("UB"), variable_id("VB"), variable_id("WB")};
inline constexpr VariableId kWindAzimuth = variable_id("AZWT");
inline constexpr VariableId kGeopotentialAltitude = variable_id("HT");
inline constexpr VariableId kHorizontalAcceleration = variable_id("AHORIZ");
inline constexpr VariableId kVerticalAcceleration = variable_id("AVERT");
inline constexpr VariableId kRelativeSpeed = variable_id("VELR");
inline constexpr Triple kWind{variable_id("WXI"), variable_id("WYI"), variable_id("WZI")};
inline constexpr Triple kAirVelocity{variable_id("VAXI"), variable_id("VAYI"), variable_id("VAZI")};
inline constexpr VariableId kAirspeed = variable_id("VELA");
inline constexpr VariableId kPressure = variable_id("PRES");
inline constexpr VariableId kDensity = variable_id("DENS");
inline constexpr VariableId kTemperature = variable_id("TEMP");
inline constexpr VariableId kSpeedOfSound = variable_id("CS");
inline constexpr VariableId kMach = variable_id("MACH");
inline constexpr VariableId kDynamicPressure = variable_id("DYNP");
inline constexpr VariableId kReynolds = variable_id("REYNO");
inline constexpr Triple kInertialEuler{variable_id("ROLI"), variable_id("YAWI"), variable_id("PITI")};
inline constexpr Triple kRelativeEuler{variable_id("YAWR"), variable_id("PITR"), variable_id("ROLR")};
inline constexpr Triple kAerodynamicAngles{variable_id("ALPHA"), variable_id("BETA"), variable_id("BNKANG")};
inline constexpr Triple kInertialAerodynamicAngles{variable_id("ALPHAI"), variable_id("BETAI"), variable_id("BNKANI")};
// [IB] = C_BI row by row.
inline constexpr std::array kBodyAxes{variable_id("IB11"), variable_id("IB12"), variable_id("IB13"),
                                      variable_id("IB21"), variable_id("IB22"), variable_id("IB23"),
                                      variable_id("IB31"), variable_id("IB32"), variable_id("IB33")};
inline constexpr VariableId kAlpha = variable_id("ALPHA");
inline constexpr VariableId kBeta = variable_id("BETA");
inline constexpr VariableId kBank = variable_id("BNKANG");
inline constexpr VariableId kTotalAlpha = variable_id("ALPTOT");
inline constexpr VariableId kCd = variable_id("CD");
inline constexpr VariableId kCl = variable_id("CL");
inline constexpr VariableId kCy = variable_id("CY");
inline constexpr VariableId kCa = variable_id("CA");
inline constexpr VariableId kCn = variable_id("CN");
inline constexpr VariableId kDrag = variable_id("DRAG");
inline constexpr VariableId kLift = variable_id("LIFT");
inline constexpr VariableId kSide = variable_id("SIDE");
inline constexpr Triple kAeroForceB{variable_id("FAXB"), variable_id("FAYB"), variable_id("FAZB")};
inline constexpr VariableId kThrust = variable_id("THRUST");
inline constexpr Triple kGravity{variable_id("GXI"), variable_id("GYI"), variable_id("GZI")};
inline constexpr VariableId kGravityMagnitude = variable_id("GMAG");
inline constexpr Triple kSensed{variable_id("ASXI"), variable_id("ASYI"), variable_id("ASZI")};
inline constexpr Triple kSensedB{variable_id("AXB"), variable_id("AYB"), variable_id("AZB")};
inline constexpr VariableId kSensedMagnitude = variable_id("ASM");
inline constexpr VariableId kMass = variable_id("MASS");
inline constexpr VariableId kWeight = variable_id("WEIGHT");
inline constexpr VariableId kPropellant = variable_id("WPROP");
inline constexpr VariableId kWeightRate = variable_id("WDOT");
inline constexpr VariableId kPropellantConsumed = variable_id("WELCON");
inline constexpr VariableId kJettisoned = variable_id("WJETTM");
inline constexpr VariableId kImpulse = variable_id("DVIMP");
inline constexpr VariableId kImpulsePropellant = variable_id("WPIMP");
inline constexpr VariableId kThrottle = variable_id("ETA");
inline constexpr VariableId kVacuumThrust = variable_id("TVAC");
inline constexpr Triple kThrustForceB{variable_id("FTXB"), variable_id("FTYB"), variable_id("FTZB")};
inline constexpr VariableId kDeliveredIsp = variable_id("ISP");
inline constexpr VariableId kVacuumIsp = variable_id("ISPV");
// The integrals of Eq. VII-28, in their state order from kVelocityLossIndex.
inline constexpr std::array kVelocityLosses{variable_id("VIDEAL"), variable_id("TVLR"), variable_id("DLR"),
                                            variable_id("GLR"), variable_id("ATLR")};
inline constexpr VariableId kLossSum = variable_id("DVLOSS");
inline constexpr VariableId kVelocityMargin = variable_id("DVMAR");
inline constexpr VariableId kMarginRequired = variable_id("DVREQ");
inline constexpr VariableId kExcessVelocity = variable_id("DVEXC");

// The attitude angles, all three sets, and their rates in the same order (Eqs. VII-11 to VII-13).
inline constexpr std::array kAttitudeAngles{kAerodynamicAngles[0], kAerodynamicAngles[1], kAerodynamicAngles[2],
                                            kInertialEuler[0],     kInertialEuler[1],     kInertialEuler[2],
                                            kRelativeEuler[0],     kRelativeEuler[1],     kRelativeEuler[2]};
inline constexpr std::array kAttitudeAngleRates{variable_id("ALPDOT"), variable_id("BETDOT"), variable_id("BNKDOT"),
                                                variable_id("ROLIDT"), variable_id("YAWIDT"), variable_id("PITIDT"),
                                                variable_id("YAWRDT"), variable_id("PITRDT"), variable_id("ROLRDT")};
inline constexpr Triple kBodyRates{variable_id("ROLBD"), variable_id("PITBD"), variable_id("YAWBD")};

// The target vehicle (Eq. VII-37), written by evaluate_derivative when the deck flies one.
inline constexpr Triple kTargetPosition{variable_id("XIT"), variable_id("YIT"), variable_id("ZIT")};
inline constexpr Triple kTargetVelocity{variable_id("VXIT"), variable_id("VYIT"), variable_id("VZIT")};
inline constexpr Triple kTargetAcceleration{variable_id("AXIT"), variable_id("AYIT"), variable_id("AZIT")};
inline constexpr Triple kRelativePosition{variable_id("DXI"), variable_id("DYI"), variable_id("DZI")};
inline constexpr Triple kRelativeVelocityToTarget{variable_id("DVXI"), variable_id("DVYI"), variable_id("DVZI")};
inline constexpr Triple kRelativeAcceleration{variable_id("DAXI"), variable_id("DAYI"), variable_id("DAZI")};

// Written by evaluate_auxiliary (besides the "orbit" and "range" categories and the attitude).
inline constexpr std::array kLatitudesLongitudes{variable_id("GDLAT"), variable_id("GCLAT"), variable_id("LONG"),
                                                 variable_id("LONGI")};
inline constexpr std::array kHeadings{variable_id("GAMMAI"), variable_id("AZVELI"), variable_id("GAMMAR"),
                                      variable_id("AZVELR"), variable_id("GAMMAA"), variable_id("AZVELA")};

inline void set_components(VariableValues& values, const Triple& ids, const Vec3& v) {
  values[ids[0]] = v.x();
  values[ids[1]] = v.y();
  values[ids[2]] = v.z();
}

[[nodiscard]] inline Vec3 components(const VariableValues& values, const Triple& ids) {
  return {values[ids[0]], values[ids[1]], values[ids[2]]};
}

// The dictionary variable of C_BI(row, column).
[[nodiscard]] inline VariableId body_axes_element(Eigen::Index row, Eigen::Index column) {
  return kBodyAxes[static_cast<std::size_t>(3 * row + column)];
}

inline void set_body_axes(VariableValues& values, const Mat3& C_BI) {
  for (Eigen::Index i = 0; i < 3; ++i)
    for (Eigen::Index j = 0; j < 3; ++j) values[body_axes_element(i, j)] = C_BI(i, j);
}

[[nodiscard]] inline Mat3 body_axes_C_BI(const VariableValues& values) {
  Mat3 C_BI;
  for (Eigen::Index i = 0; i < 3; ++i)
    for (Eigen::Index j = 0; j < 3; ++j) C_BI(i, j) = values[body_axes_element(i, j)];
  return C_BI;
}

}  // namespace openpost::dynamics::variable_groups
