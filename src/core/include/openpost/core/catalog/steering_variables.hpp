#pragma once
// Output variables of steering: attitude angles, body rates, quaternion (manual Eqs. V-40 to V-68): rows of the variable dictionary (variable_catalog.hpp).

#include <array>

#include "openpost/core/variable_info.hpp"

namespace openpost::catalog {

// Every one is defined whatever the steering (docs/steering.md). The Euler angles a phase does
// not steer come from the actual body axes [IB] (Eqs. VII-9, VII-10): in each evaluation of the
// equations of motion when the derivative reads them, else with the auxiliary outputs, where
// prints and event criteria read them.
inline constexpr std::array kSteeringVariables = std::to_array<VariableInfo>({
    {"IB11", Dimension::dimensionless, "attitude", "[IB], the inertial-to-body direction cosines (v_B = [IB] v_I; POST's IB(I)), row 1 column 1: x_B along the inertial X axis", ComputedAt::forces},
    {"IB12", Dimension::dimensionless, "attitude", "[IB] row 1 column 2: x_B along the inertial Y axis", ComputedAt::forces},
    {"IB13", Dimension::dimensionless, "attitude", "[IB] row 1 column 3: x_B along the inertial Z axis", ComputedAt::forces},
    {"IB21", Dimension::dimensionless, "attitude", "[IB] row 2 column 1: y_B along the inertial X axis", ComputedAt::forces},
    {"IB22", Dimension::dimensionless, "attitude", "[IB] row 2 column 2: y_B along the inertial Y axis", ComputedAt::forces},
    {"IB23", Dimension::dimensionless, "attitude", "[IB] row 2 column 3: y_B along the inertial Z axis", ComputedAt::forces},
    {"IB31", Dimension::dimensionless, "attitude", "[IB] row 3 column 1: z_B along the inertial X axis", ComputedAt::forces},
    {"IB32", Dimension::dimensionless, "attitude", "[IB] row 3 column 2: z_B along the inertial Y axis", ComputedAt::forces},
    {"IB33", Dimension::dimensionless, "attitude", "[IB] row 3 column 3: z_B along the inertial Z axis", ComputedAt::forces},
    {"ROLI", Dimension::angle, "attitude", "inertial roll Euler angle, from the launch frame L (Eq. III-5)", ComputedAt::forces},
    {"YAWI", Dimension::angle, "attitude", "inertial yaw Euler angle, from the launch frame L (Eq. III-5)", ComputedAt::forces},
    {"PITI", Dimension::angle, "attitude", "inertial pitch Euler angle, from the launch frame L (Eq. III-5)", ComputedAt::forces},
    {"YAWR", Dimension::angle, "attitude", "relative yaw Euler angle, from the geographic frame G (Eq. III-7)", ComputedAt::forces},
    {"PITR", Dimension::angle, "attitude", "relative pitch Euler angle, from the geographic frame G (Eq. III-7)", ComputedAt::forces},
    {"ROLR", Dimension::angle, "attitude", "relative roll Euler angle, from the geographic frame G (Eq. III-7)", ComputedAt::forces},
    {"ALPHAI", Dimension::angle, "attitude", "inertial angle of attack: the aerodynamic angle of attack about the inertial velocity (Fig. III-8), third rotation", ComputedAt::forces},
    {"BETAI", Dimension::angle, "attitude", "inertial sideslip angle, positive nose left, about the inertial velocity (Fig. III-8), second rotation", ComputedAt::forces},
    {"BNKANI", Dimension::angle, "attitude", "inertial bank angle, about the inertial velocity vector (Fig. III-8), first rotation", ComputedAt::forces},
    {"ROLBD", Dimension::angular_rate, "attitude",
     "inertial body rate about the body x (roll) axis: the commanded rate under rate steering, the attitude's rate of turn under angular steering (Eq. VII-11)", ComputedAt::forces},
    {"PITBD", Dimension::angular_rate, "attitude",
     "inertial body rate about the body y (pitch) axis: the commanded rate under rate steering, the attitude's rate of turn under angular steering", ComputedAt::forces},
    {"YAWBD", Dimension::angular_rate, "attitude",
     "inertial body rate about the body z (yaw) axis: the commanded rate under rate steering, the attitude's rate of turn under angular steering", ComputedAt::forces},
    {"ALPDOT", Dimension::angular_rate, "attitude", "rate of the angle of attack, whatever steers (Eq. VII-11) (OpenPOST name)", ComputedAt::forces},
    {"BETDOT", Dimension::angular_rate, "attitude", "rate of the sideslip angle (Eq. VII-11) (OpenPOST name)", ComputedAt::forces},
    {"BNKDOT", Dimension::angular_rate, "attitude", "rate of the bank angle (Eq. VII-11) (OpenPOST name)", ComputedAt::forces},
    {"ROLIDT", Dimension::angular_rate, "attitude", "rate of the inertial roll Euler angle (Eq. VII-12) (OpenPOST name)", ComputedAt::forces},
    {"YAWIDT", Dimension::angular_rate, "attitude", "rate of the inertial yaw Euler angle (Eq. VII-12) (OpenPOST name)", ComputedAt::forces},
    {"PITIDT", Dimension::angular_rate, "attitude", "rate of the inertial pitch Euler angle (Eq. VII-12) (OpenPOST name)", ComputedAt::forces},
    {"YAWRDT", Dimension::angular_rate, "attitude", "rate of the relative yaw Euler angle (Eq. VII-13) (OpenPOST name)", ComputedAt::forces},
    {"PITRDT", Dimension::angular_rate, "attitude", "rate of the relative pitch Euler angle (Eq. VII-13) (OpenPOST name)", ComputedAt::forces},
    {"ROLRDT", Dimension::angular_rate, "attitude", "rate of the relative roll Euler angle (Eq. VII-13) (OpenPOST name)", ComputedAt::forces},
    {"GAERR1", Dimension::dimensionless, "attitude",
     "generalized acceleration steering: residual of equation 1, (GAVAR(1) - GAVAL(1)) / GATOL(1); |GAERR1| <= 1 when met, 0 without it (OpenPOST name)", ComputedAt::forces},
    {"GAERR2", Dimension::dimensionless, "attitude",
     "generalized acceleration steering: residual of equation 2 over its tolerance GATOL(2) (OpenPOST name)", ComputedAt::forces},
    {"GAERR3", Dimension::dimensionless, "attitude",
     "generalized acceleration steering: residual of equation 3 over its tolerance GATOL(3) (OpenPOST name)", ComputedAt::forces},
    {"GAITN", Dimension::dimensionless, "attitude",
     "generalized acceleration steering: Newton iterations of the last evaluation, 0 when the nominal controls meet the equations (OpenPOST name)", ComputedAt::forces},
});

}  // namespace openpost::catalog
