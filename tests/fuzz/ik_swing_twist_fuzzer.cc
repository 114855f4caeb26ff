// libFuzzer target: the swing-twist maths, joint limits, target swings and the
// planar predicates fed arbitrary doubles. Checks:
//   - ExpMap and SwingQuat/TwistQuat give unit quaternions (identity for
//     non-finite input); LogMap gives an angle in [0, pi] that ExpMap turns
//     back into the same rotation;
//   - both decompositions are finite, twist in (-pi, pi], swing angle in
//     [0, pi], flag the singularity exactly when the swing is within
//     kSwingSingularityMargin of pi, and compose back to the same rotation;
//   - CheckLimits names a joint exactly when one is outside, with a margin
//     that is > 0 then and finite for a finite configuration;
//   - TargetSwing turns +z onto the target's direction;
//   - Orient2d and InCircle signs are consistent under permutations.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fuzz_input.h"
#include "reach/ik/behavior.h"
#include "reach/ik/limits.h"
#include "reach/ik/math.h"
#include "reach/ik/predicates.h"
#include "reach/ik/swing_twist.h"

namespace reach::fuzz {
namespace {

double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

bool Unit(const Eigen::Quaterniond& q) { return IsFinite(q) && std::abs(q.norm() - 1) <= 1e-12; }

// q / |q| without overflow or underflow; false when q has no direction.
bool Direction(const Eigen::Quaterniond& q, Eigen::Quaterniond* unit) {
  if (!IsFinite(q)) return false;
  const double big = q.coeffs().cwiseAbs().maxCoeff();
  if (!(big > 0)) return false;
  const Eigen::Vector4d scaled = q.coeffs() / big;
  unit->coeffs() = scaled / scaled.norm();
  return true;
}

int Sign(double x) { return (x > 0) - (x < 0); }

void CheckDecomposition(const Eigen::Quaterniond& q, bool twist_first) {
  const SwingTwistResult r = twist_first ? DecomposeTwistSwing(q) : DecomposeSwingTwist(q);
  FUZZ_CHECK(IsFinite(r.value.swing) && std::isfinite(r.value.twist), "decomposition not finite");
  FUZZ_CHECK(r.value.twist > -kPi && r.value.twist <= kPi, "twist %.17g", r.value.twist);
  const double angle = r.value.swing.norm();
  FUZZ_CHECK(angle <= kPi * (1 + 1e-15), "swing angle %.17g", angle);
  Eigen::Quaterniond unit;
  if (!Direction(q, &unit)) {
    // No direction: the identity.
    FUZZ_CHECK(r.value.swing.isZero(0) && r.value.twist == 0 && !r.near_singularity,
               "degenerate quaternion did not decompose to the identity");
    return;
  }
  if (std::abs(kPi - angle) > 2 * kSwingSingularityMargin) {
    FUZZ_CHECK(!r.near_singularity, "singularity flagged at swing %.17g", angle);
  }
  if (std::abs(kPi - angle) < 0.5 * kSwingSingularityMargin) {
    FUZZ_CHECK(r.near_singularity, "singularity missed at swing %.17g", angle);
  }
  const Eigen::Quaterniond back =
      twist_first ? TwistQuat(r.value.twist) * SwingQuat(r.value.swing)
                  : ComposeSwingTwist(r.value);
  const double err = AngleBetween(back, unit);
  FUZZ_CHECK(err <= 1e-9, "%s recomposes %.3g rad away (swing %.17g, %.17g twist %.17g)",
             twist_first ? "twist-swing" : "swing-twist", err, r.value.swing.x(),
             r.value.swing.y(), r.value.twist);
}

// limits.h: a twist range is an arc (some v + 2 pi k within it), every finite
// angle when 2 pi wide or wider, and compared as it is where a bound or the
// value is beyond kMaxTwistAngle. Sets *near when an alias is within 1e-12
// of a bound, where rounding may decide.
bool TwistIn(const Range& r, double v, bool* near) {
  if (v >= r.min && v <= r.max) return true;
  if (!std::isfinite(v)) return false;
  if (r.max - r.min >= 2 * kPi) return true;
  if (!(std::abs(v) <= kMaxTwistAngle && std::abs(r.min) <= kMaxTwistAngle &&
        std::abs(r.max) <= kMaxTwistAngle)) {
    return false;
  }
  bool in = false;
  for (int k = -40; k <= 40; ++k) {
    const double a = v + 2 * kPi * k;
    in = in || (a >= r.min && a <= r.max);
    *near = *near || std::abs(a - r.min) < 1e-12 || std::abs(a - r.max) < 1e-12;
  }
  return in;
}

void CheckLimitsOf(FuzzReader& in) {
  LimbLimits l = DefaultLimits(static_cast<LimbKind>(in.Int(0, 3)));
  double* fields[] = {&l.base_swing.rx, &l.base_swing.ry, &l.base_twist.min, &l.base_twist.max,
                      &l.mid_flexion.min, &l.mid_flexion.max, &l.mid_twist.min, &l.mid_twist.max,
                      &l.end_swing.rx, &l.end_swing.ry};
  const uint16_t mask = static_cast<uint16_t>(in.Byte() | (in.Byte() << 8));
  for (int i = 0; i < 10; ++i) {
    if ((mask >> i) & 1) *fields[i] = in.Any(-4, 4);
  }
  LimbConfig c;
  for (int i = 0; i < 7; ++i) c[i] = in.Any(-kPi, kPi);
  FUZZ_TRACE("CheckLimits(base_swing %a %a twist %a %a flex %a %a mid_twist %a %a end_swing %a %a,"
             " config %a %a %a %a %a %a %a)\n",
             l.base_swing.rx, l.base_swing.ry, l.base_twist.min, l.base_twist.max,
             l.mid_flexion.min, l.mid_flexion.max, l.mid_twist.min, l.mid_twist.max,
             l.end_swing.rx, l.end_swing.ry, c[0], c[1], c[2], c[3], c[4], c[5], c[6]);
  const LimitCheck check = CheckLimits(l, c);
  // The first joint outside, by the documented tests.
  const bool swing_in = EllipseValue(l.base_swing, Eigen::Vector2d(c[0], c[1])) <= 1;
  bool near_bound = false;
  const bool twist_in = TwistIn(l.base_twist, c[2], &near_bound);
  const bool flex_in = c[3] >= l.mid_flexion.min && c[3] <= l.mid_flexion.max;
  const bool mid_in = TwistIn(l.mid_twist, c[4], &near_bound);
  const bool end_in = EllipseValue(l.end_swing, Eigen::Vector2d(c[5], c[6])) <= 1;
  const LimbJoint want = !swing_in  ? LimbJoint::kBaseSwing
                         : !twist_in ? LimbJoint::kBaseTwist
                         : !flex_in  ? LimbJoint::kMidFlexion
                         : !mid_in   ? LimbJoint::kMidTwist
                         : !end_in   ? LimbJoint::kEndSwing
                                     : LimbJoint::kNone;
  FUZZ_CHECK(check.joint == want || near_bound, "CheckLimits names %s, expected %s",
             ToString(check.joint), ToString(want));
  if (check.ok()) {
    FUZZ_CHECK(check.margin == 0, "margin %.17g without a violation", check.margin);
  } else {
    FUZZ_CHECK(check.margin > 0, "margin %.17g for %s", check.margin, ToString(check.joint));
    bool finite_limits = true;
    for (double* f : fields) finite_limits = finite_limits && std::isfinite(*f);
    if (IsFinite(c) && finite_limits && l.base_swing.rx > 0 && l.base_swing.ry > 0 &&
        l.end_swing.rx > 0 && l.end_swing.ry > 0) {
      FUZZ_CHECK(std::isfinite(check.margin), "infinite margin for %s of a finite config",
                 ToString(check.joint));
    }
  }
}

void CheckTargetSwing(FuzzReader& in) {
  const Eigen::Vector3d target(in.Any(-1, 1), in.Any(-1, 1), in.Any(-1, 1));
  Eigen::Vector2d swing(7, 7);
  double d = -7;
  const bool ok = TargetSwing(target, &swing, &d);
  // |target| without the squares' underflow or overflow. TargetSwing's
  // distance is target.norm() within [1e-150, 1e150] and a scaled norm
  // outside: within a few ulps of this one, not bit-identical.
  // (Eigen's stableNorm gave inf for (1, -1.797e308, 0): scaled by the
  // largest component here, corpus/ik_swing_twist/crash-oracle-norm-near-dbl-max.)
  const double biggest = target.cwiseAbs().maxCoeff();
  const double n = biggest > 0 && IsFinite(target) ? biggest * (target / biggest).norm() : 0.0;
  if (!IsFinite(target) || !(n > 0)) {
    FUZZ_CHECK(!ok && swing == Eigen::Vector2d(7, 7) && d == -7,
               "TargetSwing accepted a target at the base or not finite");
    return;
  }
  FUZZ_CHECK(ok, "TargetSwing refused (%.17g, %.17g, %.17g)", target.x(), target.y(), target.z());
  // Relative, plus a few of the smallest doubles: a subnormal |target| has
  // fewer bits, and one ulp of it can be 2e-15 of it.
  const bool same_distance =
      std::isfinite(n) ? std::abs(d - n) <= 1e-15 * n + 4 * std::numeric_limits<double>::denorm_min()
                       : d == n;
  FUZZ_CHECK(IsFinite(swing) && swing.norm() <= kPi * (1 + 1e-15) && same_distance,
             "swing (%.17g, %.17g) distance %.17g, |target| %.17g: target (%a, %a, %a)",
             swing.x(), swing.y(), d, n, target.x(), target.y(), target.z());
  if (!std::isfinite(n)) return;  // |target| overflows: the direction is that of target / inf
  // Scaled by the largest component first, so that a tiny target has a
  // direction too.
  const Eigen::Vector3d dir = (target / target.cwiseAbs().maxCoeff()).normalized();
  const Eigen::Vector3d z = SwingQuat(swing) * Eigen::Vector3d::UnitZ();
  FUZZ_CHECK((z - dir).norm() <= 1e-9,
             "SwingQuat(swing) z misses the direction by %.3g: target (%.17g, %.17g, %.17g) "
             "swing (%.17g, %.17g)",
             (z - dir).norm(), target.x(), target.y(), target.z(), swing.x(), swing.y());
}

void CheckPredicates(FuzzReader& in) {
  Eigen::Vector2d p[4];
  for (Eigen::Vector2d& v : p) v = Eigen::Vector2d(in.Any(-1, 1), in.Any(-1, 1));
  if (in.Bool()) {  // nearly collinear or co-circular configurations
    p[2] = p[0] + in.Finite(-2, 2) * (p[1] - p[0]);
    if (in.Bool()) p[3] = p[1] + in.Finite(-2, 2) * (p[2] - p[1]);
  }
  for (const Eigen::Vector2d& v : p) {
    // The documented exact range.
    for (int i = 0; i < 2; ++i) {
      const double a = std::abs(v[i]);
      if (!(a == 0 || (a > 0x1p-250 && a < 0x1p250))) return;
    }
  }
  const int o = Sign(Orient2d(p[0], p[1], p[2]));
  FUZZ_CHECK(Sign(Orient2d(p[1], p[2], p[0])) == o && Sign(Orient2d(p[2], p[0], p[1])) == o &&
                 Sign(Orient2d(p[1], p[0], p[2])) == -o,
             "Orient2d signs differ under permutation");
  const int c = Sign(InCircle(p[0], p[1], p[2], p[3]));
  FUZZ_CHECK(Sign(InCircle(p[1], p[2], p[0], p[3])) == c &&
                 Sign(InCircle(p[1], p[0], p[2], p[3])) == -c,
             "InCircle signs differ under permutation");
}

}  // namespace
}  // namespace reach::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace reach;
  using namespace reach::fuzz;
  FuzzReader in(data, size);

  const Eigen::Vector3d r(in.Any(-4, 4), in.Any(-4, 4), in.Any(-4, 4));
  const Eigen::Quaterniond e = ExpMap(r);
  FUZZ_CHECK(Unit(e), "ExpMap not unit (norm %.17g)", e.norm());
  if (!IsFinite(r) || !std::isfinite(r.norm())) {
    FUZZ_CHECK(e.coeffs() == Eigen::Quaterniond::Identity().coeffs(),
               "ExpMap of a non-finite vector is not the identity");
  }
  FUZZ_CHECK(Unit(SwingQuat(Eigen::Vector2d(r.x(), r.y()))), "SwingQuat not unit");
  if (std::isfinite(r.z())) FUZZ_CHECK(Unit(TwistQuat(r.z())), "TwistQuat not unit");

  Eigen::Quaterniond q;
  switch (in.Byte() % 4) {
    case 0: q = e; break;
    case 1:  // a swing near pi: the singularity and its neighbourhood
      q = SwingQuat(Eigen::Vector2d(std::cos(r.x()), std::sin(r.x())) *
                    (kPi - std::abs(in.Any(-1e-5, 1e-5)))) *
          TwistQuat(in.Finite(-kPi, kPi));
      break;
    default:
      q = Eigen::Quaterniond(in.Any(-1, 1), in.Any(-1, 1), in.Any(-1, 1), in.Any(-1, 1));
      break;
  }
  FUZZ_TRACE("q wxyz (%a %a %a %a)\n", q.w(), q.x(), q.y(), q.z());
  const Eigen::Vector3d log = LogMap(q);
  FUZZ_CHECK(IsFinite(log) && log.norm() <= kPi * (1 + 1e-15), "LogMap angle %.17g", log.norm());
  Eigen::Quaterniond unit;
  if (Direction(q, &unit)) {
    const double err = AngleBetween(ExpMap(log), unit);
    FUZZ_CHECK(err <= 1e-9, "ExpMap(LogMap(q)) is %.3g rad from q", err);
  }
  CheckDecomposition(q, false);
  CheckDecomposition(q, true);
  CheckLimitsOf(in);
  CheckTargetSwing(in);
  CheckPredicates(in);
  return 0;
}
