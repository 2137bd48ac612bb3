#pragma once
// Fixed-size vector and matrix aliases used throughout OpenPOST (SI units inside, STYLE.md P7).
// Frame and point are carried by the variable name (STYLE.md P8, docs/conventions.md):
// r_I is a position in the inertial frame, C_BI maps inertial components to body components.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace openpost {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

}  // namespace openpost
