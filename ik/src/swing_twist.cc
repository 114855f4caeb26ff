#include "reach/ik/swing_twist.h"

#include <cmath>

#include "reach/ik/math.h"

namespace reach {
namespace {

// Below this angle ExpMap uses the Taylor series of sin(a/2)/a: the direct
// quotient is 0/0 at a = 0, and the series' first omitted term (a^6/645120)
// is below double precision here.
constexpr double kSeriesAngle = 1e-3;

// sin(a/2)/a, exact to double precision for every a >= 0.
double HalfSinc(double a) {
  if (a < kSeriesAngle) {
    const double a2 = a * a;
    return 0.5 - a2 / 48.0 + a2 * a2 / 3840.0;
  }
  return std::sin(0.5 * a) / a;
}

// 2 beta / sin(beta) with beta = atan2(s, c), s >= 0, c >= 0, s^2 + c^2 = 1:
// the factor that turns the (x, y) part of a swing quaternion into its 2D
// axis-angle (paper eq. 6). Its limit at s = 0 is 2 / c.
double SwingFactor(double s, double c) {
  if (s > 0) return 2.0 * std::atan2(s, c) / s;
  return c > 0 ? 2.0 / c : 2.0;
}

// Unit copy of q; false when q has no direction (zero or not finite).
bool Normalized(const Eigen::Quaterniond& q, Eigen::Quaterniond* out) {
  const double n2 = q.coeffs().squaredNorm();
  // Fast path; fails for NaN, Inf, zero, and squares that under- or overflow.
  if (n2 > 1e-280 && n2 < 1e280) {
    out->coeffs() = q.coeffs() * (1.0 / std::sqrt(n2));
    return true;
  }
  if (!IsFinite(q)) return false;
  const double big = q.coeffs().cwiseAbs().maxCoeff();
  if (!(big > 0)) return false;
  const Eigen::Vector4d scaled = q.coeffs() / big;
  out->coeffs() = scaled / scaled.norm();
  return true;
}

// 2 tau for a half angle tau in [-pi, pi], wrapped to (-pi, pi] (cheaper
// than WrapAngle's remainder on the solver's path).
double WrapDouble(double tau) {
  double a = 2.0 * tau;
  if (a > kPi) a -= 2.0 * kPi;
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

// The swing angle 2 atan2(|qxy|, |qzw|) is within kSwingSingularityMargin of
// pi exactly when |qzw| < sin(margin / 2); for so small a margin that is
// margin / 2 to double precision.
constexpr double kSingularCzw = 0.5 * kSwingSingularityMargin;

// |(qz, qw)| and the unit direction (ct, st) = (qw, qz) / |(qz, qw)|, the
// cosine and sine of the half twist atan2(qz, qw). Near the swing singularity
// the squares underflow (to zero, or to subnormals with a few bits left)
// while atan2 still gives a twist: scaling by a power of two, which is exact,
// keeps (ct, st) consistent with it so swing and twist compose back to q.
struct HalfTwist {
  double czw, ct, st;
};
HalfTwist HalfTwistOf(const Eigen::Quaterniond& q) {
  double z = q.z(), w = q.w(), unscale = 1.0;
  if (std::abs(z) < 1e-150 && std::abs(w) < 1e-150) {
    z *= 0x1p600;
    w *= 0x1p600;
    unscale = 0x1p-600;
  }
  const double c = std::sqrt(z * z + w * w);
  if (!(c > 0)) return {0.0, 1.0, 0.0};
  return {c * unscale, w / c, z / c};
}

}  // namespace

Eigen::Quaterniond ExpMap(const Eigen::Vector3d& axis_angle) {
  if (!IsFinite(axis_angle)) return Eigen::Quaterniond::Identity();
  const double a = axis_angle.norm();
  if (!std::isfinite(a)) return Eigen::Quaterniond::Identity();
  const double k = HalfSinc(a);
  return Eigen::Quaterniond(std::cos(0.5 * a), k * axis_angle.x(), k * axis_angle.y(),
                            k * axis_angle.z());
}

Eigen::Vector3d LogMap(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q;
  if (!Normalized(q_in, &q)) return Eigen::Vector3d::Zero();
  // q and -q are the same rotation: take w >= 0 so the angle is in [0, pi].
  const double sign = q.w() < 0 ? -1.0 : 1.0;
  const double w = sign * q.w();
  const Eigen::Vector3d v = sign * q.vec();
  const double s = v.norm();
  return SwingFactor(s, w) * v;
}

Eigen::Quaterniond SwingQuat(const Eigen::Vector2d& swing) {
  return ExpMap(Eigen::Vector3d(swing.x(), swing.y(), 0.0));
}

Eigen::Quaterniond TwistQuat(double twist) {
  return Eigen::Quaterniond(std::cos(0.5 * twist), 0.0, 0.0, std::sin(0.5 * twist));
}

// With q = swing(beta, a) * twist(tau) (half angles beta, tau; a the unit
// swing axis in x-y), expanding the product gives
//   qw = cos(beta) cos(tau), qz = cos(beta) sin(tau),
//   (qx, qy) = sin(beta) R(-tau) a.
// So tau = atan2(qz, qw) and a sin(beta) = R(tau) (qx, qy).
SwingTwistResult DecomposeSwingTwist(const Eigen::Quaterniond& q_in) {
  SwingTwistResult result;
  Eigen::Quaterniond q;
  if (!Normalized(q_in, &q)) return result;
  const auto [czw, ct, st] = HalfTwistOf(q);
  const double sxy = std::sqrt(q.x() * q.x() + q.y() * q.y());
  // At czw = 0 (z mapped onto -z) the half twist is atan2(0, 0) = 0: twist 0,
  // swing pi about (qx, qy), as documented.
  const double tau = std::atan2(q.z(), q.w());
  const double k = SwingFactor(sxy, czw);
  result.value.swing = k * Eigen::Vector2d(ct * q.x() - st * q.y(), st * q.x() + ct * q.y());
  result.value.twist = WrapDouble(tau);
  result.near_singularity = czw < kSingularCzw;
  return result;
}

// Paper eqs. 5 and 6: q = twist(tau) * swing(beta, a) expands to
//   qw = cos(beta) cos(tau), qz = cos(beta) sin(tau),
//   (qx, qy) = sin(beta) R(tau) a,
// so v4 = 2 atan2(qz, qw) (eq. 5) and the swing is
// (2 beta / sin(beta)) R(-tau) (qx, qy) with beta = atan2(|qxy|, |qzw|) (eq. 6).
// Taking q or -q changes tau by pi: R(-tau) (qx, qy) is unchanged and the
// twist is wrapped, so no sign convention on q is needed.
SwingTwistResult DecomposeTwistSwing(const Eigen::Quaterniond& q_in) {
  SwingTwistResult result;
  Eigen::Quaterniond q;
  if (!Normalized(q_in, &q)) return result;
  const auto [czw, ct, st] = HalfTwistOf(q);
  const double sxy = std::sqrt(q.x() * q.x() + q.y() * q.y());
  const double tau = std::atan2(q.z(), q.w());  // eq. 5 (halved)
  const double k = SwingFactor(sxy, czw);  // 2 beta / sin(beta), eq. 6
  result.value.swing = k * Eigen::Vector2d(ct * q.x() + st * q.y(), -st * q.x() + ct * q.y());
  result.value.twist = WrapDouble(tau);
  result.near_singularity = czw < kSingularCzw;
  return result;
}

Eigen::Quaterniond ComposeSwingTwist(const SwingTwist& st) {
  return SwingQuat(st.swing) * TwistQuat(st.twist);
}

}  // namespace reach
