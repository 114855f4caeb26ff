// Small numeric helpers shared by the whole ik layer.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace reach {

inline constexpr double kPi = std::numbers::pi;

// Degrees to radians and back.
constexpr double Deg(double degrees) { return degrees * (kPi / 180.0); }
constexpr double ToDeg(double radians) { return radians * (180.0 / kPi); }

// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

inline bool IsFinite(double x) { return std::isfinite(x); }
template <typename Derived>
bool IsFinite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}
inline bool IsFinite(const Eigen::Quaterniond& q) { return q.coeffs().allFinite(); }

// A quaternion counts as unit when | |q| - 1 | <= kUnitTolerance.
inline constexpr double kUnitTolerance = 1e-6;
inline bool IsUnit(const Eigen::Quaterniond& q) {
  return IsFinite(q) && std::abs(q.norm() - 1.0) <= kUnitTolerance;
}

}  // namespace reach
