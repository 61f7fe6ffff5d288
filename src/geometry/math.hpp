// Small linear-algebra value types used everywhere (Eigen, fixed size, no allocation).
// Conventions: right-handed frames; a quaternion q maps body-frame vectors to the
// world frame (x_world = position + q * x_body); all quantities in one consistent unit system.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace rdem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

inline constexpr double kPi = 3.14159265358979323846;

/// Skew-symmetric matrix such that skew(a) * b == a.cross(b).
inline Mat3 skew(const Vec3& a) {
  Mat3 m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

}  // namespace rdem
