#include "reach/ik/solve.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reach/ik/math.h"
#include "reach/ik/swing_twist.h"

#include "effector_link.h"

namespace reach {
namespace {

using ik_detail::EffectorF;
using ik_detail::EffectorFOf;
using ik_detail::EffectorLink;
using ik_detail::MakeEffectorLink;

// Relative tolerance of the degenerate cases: the goal counts as at the base
// when |e| <= kDegenerateTolerance (upper + lower), and as on the y axis when
// its distance from that axis is <= kDegenerateTolerance |e| (the swivel
// frame's u then turns by more than ~1e-7 rad per ulp of e).
constexpr double kDegenerateTolerance = 1e-9;

// Goals out of reach by less than kReachSlack (upper + lower) are solved at
// the bound: a fully extended pose put through FK and back lands on |e| =
// upper + lower only to rounding.
constexpr double kReachSlack = 1e-12;

// The orbit-circle frame of eq. 1 for the unit end direction n, or false when
// n is (nearly) the y axis. With h = |(nx, nz)|, the projection of -y onto the
// plane normal to n, -y + (y.n) n, has norm h and equals
// (ny nx, -h^2, ny nz): written this way it loses no precision near the axis.
// v = u x n works out to (-nz, 0, nx) / h. A mirrored limb takes u from +y and
// v = n x u, which is -u and the same v.
bool SwivelBasis(const Eigen::Vector3d& n, bool mirrored, Eigen::Vector3d* u, Eigen::Vector3d* v) {
  const double h = std::sqrt(n.x() * n.x() + n.z() * n.z());
  if (!(h > kDegenerateTolerance)) return false;
  const double sign = mirrored ? -1.0 : 1.0;
  const double inv_h = 1.0 / h;
  const double k = sign * n.y() * inv_h;
  *u = Eigen::Vector3d(k * n.x(), -sign * h, k * n.z());
  *v = Eigen::Vector3d(-n.z() * inv_h, 0.0, n.x() * inv_h);
  return true;
}

// Norms beyond this are recomputed without squaring.
constexpr double kHuge = 1e150;
// Limbs (upper + lower) outside this range are refused as invalid input.
constexpr double kMinUnit = 1e-300;
constexpr double kMaxUnit = 1e300;
// A bone (or end offset) smaller than kMinLengthRatio (solve.h) against the
// other lengths is lost in their sum: the triangle no longer closes in
// floating point and eq. 1's normalisation divides 0 by 0. Such limbs are
// refused, not solved wrongly.

bool ProportionedLimb(const Limb& limb) {
  const double u = limb.upper, l = limb.lower;
  const double offset = limb.end_offset.stableNorm();
  return u >= kMinLengthRatio * l && l >= kMinLengthRatio * u &&
         offset * kMinLengthRatio <= u + l;
}

bool ValidRange(const Range& r) {
  return IsFinite(r.min) && IsFinite(r.max) && r.min <= r.max;
}
bool ValidEllipse(const SwingEllipse& e) {
  return IsFinite(e.rx) && IsFinite(e.ry) && e.rx > 0 && e.ry > 0;
}
bool ValidLimits(const LimbLimits& l) {
  return ValidEllipse(l.base_swing) && ValidRange(l.base_twist) && ValidRange(l.mid_flexion) &&
         ValidRange(l.mid_twist) && ValidEllipse(l.end_swing);
}

bool ValidLength(double d) { return d > 0 && std::isfinite(d); }

// The triangle base-mid-end of sides d1 (upper), d2 (mid to end point) and L
// (|e|), as the four factors of Heron's formula. Each difference is taken
// between input lengths, so no precision is lost at full extension or fold:
//   A = d1 + d2 - L, B = L - d1 + d2, C = L + d1 - d2, D = d1 + d2 + L.
struct Triangle {
  double a, b, c, d;
};
Triangle MakeTriangle(double d1, double d2, double len) {
  return Triangle{std::max(0.0, d1 + d2 - len), std::max(0.0, len - d1 + d2),
                  std::max(0.0, len + d1 - d2), d1 + d2 + len};
}

// What the common stages (eqs. 1, 3, 4, 5-6) need from the flexion stage.
struct Flexion {
  double v3 = 0;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // q(0, v3, 0)
  // (x, y) of f in eq. 4, up to a positive factor. For the plain limb f_y = 0
  // and f_x = d2 sin(v3) >= 0, so (1, 0) gives the same atan2 and stays
  // defined at full extension.
  double fx = 1, fy = 0;
  double fz = 0;  // the effector point: z of R_y(v3) w (eq. 4's f is its x, y)
  // The effector point: |(fx, fy)|, the true distance of the effector from
  // the upper bone's axis (EffectorBaseAngle), even where (fx, fy) is set to
  // eq. 4's limiting direction (1, 0).
  double fn = 0;
};

// Paper eq. 2 with the minus sign: v3 = pi - acos((d1^2 + d2^2 - L^2) / (2 d1 d2)).
// With X that cosine, 1 + X = A D / (2 d1 d2) and 1 - X = B C / (2 d1 d2), so
// the half angles come from the triangle without any trig:
// sin(v3/2) ~ sqrt(A D), cos(v3/2) ~ sqrt(B C).
Flexion PlainFlexion(const Triangle& t) {
  Flexion f;
  const double s = std::sqrt(t.a * t.d);
  const double c = std::sqrt(t.b * t.c);
  const double inv_norm = 1.0 / std::sqrt(s * s + c * c);
  f.q = Eigen::Quaterniond(c * inv_norm, 0.0, s * inv_norm, 0.0);
  f.v3 = 2.0 * std::atan2(s, c);
  return f;
}

// The flexion v3 and eq. 4's f (effector_link.h). Of the two flexions at a
// distance, Solve takes v3 + gamma in [0, pi]: eq. 2's minus sign when the
// offset is zero.
Flexion EffectorFlexion(const EffectorLink& l, double v3) {
  Flexion f;
  f.v3 = v3;
  f.q = Eigen::Quaterniond(std::cos(0.5 * v3), 0.0, std::sin(0.5 * v3), 0.0);
  const EffectorF ef = EffectorFOf(l, v3);  // the intervals' f, bit for bit
  f.fx = ef.x;
  f.fy = ef.y;
  f.fn = ef.norm;
  f.fz = l.w.z() * std::cos(v3) - l.w.x() * std::sin(v3);
  return f;
}
// theta = v3 + gamma from |e|^2 = |w|^2 + d1^2 + 2 d1 rho cos(theta) by its
// half angle: 1 - cos(theta) ~ reach_max^2 - L^2 and 1 + cos(theta) ~
// L^2 - reach_min^2, each a product of a difference of lengths. An acos of the
// cosine would be off by ~sqrt(eps) next to either bound.
double EffectorFlexionAngle(const EffectorLink& l, double len) {
  if (!(l.rho > 0)) return 0;  // distance independent of v3
  const double s = std::sqrt(std::max(0.0, l.reach_max - len) * (l.reach_max + len));
  const double c = std::sqrt(std::max(0.0, len - l.reach_min) * (len + l.reach_min));
  return 2.0 * std::atan2(s, c) - l.gamma;
}

// Upper end of the flexion range for the folded closest pose, within [0, pi].
double FoldLimit(const LimbLimits& limits) {
  const double m = limits.mid_flexion.max;
  return IsFinite(m) ? std::clamp(m, 0.0, kPi) : kPi;
}

// (cos, sin) of alpha, the angle at the base between the upper bone and e, up
// to a positive factor.
struct BaseAngle {
  double ca, sa;
};
// For the plain limb, from the flexion actually used, like the effector's
// below: the end is at p = (d2 sin v3, 0, d1 + d2 cos v3) in the upper bone's
// frame, and with (c, s) = (cos, sin)(v3 / 2) of flex.q (unit),
// d1 + d2 cos(v3) = (d1 + d2) c^2 + (d1 - d2) s^2, d2 sin(v3) = 2 d2 s c.
// The end then lands on the goal ray, and only |p| carries v3's rounding,
// which moves it by ~d1 times that. Alpha from the triangle of the goal
// distance (d1 cos(alpha) ~ d1^2 + L^2 - d2^2, d1 sin(alpha) ~ sqrt(A B C D))
// is fixed by differences of the long sides only to ~eps / d1 rad when d1 is
// far shorter than d2, which turned the lower bone off the ray by that
// (FK 3.4e-8 off at d1 = 2.6e-12 d2: corpus/ik_solve/crash-tiny-upper-bone-fk-miss).
BaseAngle PlainBaseAngle(double d1, double d2, const Flexion& flex) {
  const double c = flex.q.w(), s = flex.q.y();
  return BaseAngle{(d1 + d2) * c * c + (d1 - d2) * s * s, 2.0 * d2 * s * c};
}
// For the effector point, from the flexion actually used: the effector is at
// p = (0, 0, d1) + R_y(v3) w in the upper bone's frame, and (fx, fy) of
// eq. 4 are p's x and y. Taking alpha from p rather than from the triangle of
// the goal distance keeps it consistent with v3 (the effector lands on the
// goal ray; only |p| carries v3's rounding).
BaseAngle EffectorBaseAngle(double d1, const Flexion& flex) {
  return BaseAngle{d1 + flex.fz, flex.fn};
}

// Eqs. 1, 3, 4 and 5-6 from the swivel frame and the angle at the base. n,
// u, v: the orbit frame.
void SolveFromTriangle(const Eigen::Vector3d& n, const Eigen::Vector3d& u,
                       const Eigen::Vector3d& v, BaseAngle alpha, const Flexion& flex,
                       double swivel, const LimbGoal& goal, LimbConfig* config) {
  // Eq. 1: m = c + r (u cos phi + v sin phi) with c = n d1 cos(alpha),
  // r = d1 sin(alpha).
  double ca = alpha.ca;
  double sa = alpha.sa;
  const double cs_scale = 1.0 / std::sqrt(ca * ca + sa * sa);
  ca *= cs_scale;
  sa *= cs_scale;
  const double cphi = std::cos(swivel);
  const double sphi = std::sin(swivel);
  const Eigen::Vector3d w = cphi * u + sphi * v;  // unit, normal to n
  const Eigen::Vector3d m = ca * n + sa * w;      // m / d1

  // Eq. 3: the swing taking z to m, about z x m. Its quaternion is the
  // normalized (1 + z.m, z x m); the 2D axis-angle needs the angle itself.
  // Near m = -z, 1 + m_z cancels (to rounding noise larger than the true
  // value, which turned the quaternion away from the axis-angle's pi); there
  // it is (1 - m_z^2) / (1 - m_z) = hxy^2 / (1 - m_z), and the quaternion is
  // scaled by 1 / hxy so that nothing is squared below the double range.
  // The axis comes from m's x-y part (mx, my) over its norm hm. Squares below
  // ~1e-308 lose bits, and so does a subnormal norm (a few bits left at
  // 1e-318, where (ax, ay) came out ~1e-6 off unit and (v0, v1) swung by that
  // much more or less than the angle: FK 6.4e-7 off a full-reach goal on -z,
  // corpus/ik_solve/crash-subnormal-swing-axis-fk-miss): below 1e-140 the part
  // is scaled by 2^600 (exactly) first.
  double mx = m.x(), my = m.y();
  double hxy = std::sqrt(mx * mx + my * my);
  double hm = hxy;
  if (hxy < 1e-140) {
    mx *= 0x1p600;
    my *= 0x1p600;
    hm = std::sqrt(mx * mx + my * my);
    hxy = hm * 0x1p-600;
  }
  Eigen::Quaterniond q_swing;
  if (hm > 0) {
    const double ax = mx / hm, ay = my / hm;  // the unit swing axis is (-ay, ax)
    const double angle = std::atan2(hxy, m.z());
    (*config)[0] = -ay * angle;
    (*config)[1] = ax * angle;
    if (m.z() >= 0) {
      q_swing = Eigen::Quaterniond(1.0 + m.z(), -m.y(), m.x(), 0.0);
    } else {
      q_swing = Eigen::Quaterniond(hxy / (1.0 - m.z()), -ay, ax, 0.0);
    }
    q_swing.normalize();
  } else if (m.z() > 0) {
    (*config)[0] = (*config)[1] = 0;
    q_swing = Eigen::Quaterniond::Identity();
  } else {  // m = -z: swing pi about x (never within limits)
    (*config)[0] = kPi;
    (*config)[1] = 0;
    q_swing = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
  }

  // Eq. 4: v2 = atan2(fx gy - fy gx, fx gx + fy gy), g = q_swing^-1 e. Only the
  // direction of (gx, gy) matters; it is that of the part of e normal to m,
  // L sin(alpha) (sin(alpha) n - cos(alpha) w). Taking k = sin(alpha) n -
  // cos(alpha) w keeps the direction defined at full extension (alpha = 0,
  // where it is the limit -w of the bent limb, so v2 is continuous there).
  const Eigen::Vector3d k = q_swing.conjugate() * (sa * n - ca * w);
  const double p = flex.fx * k.x() + flex.fy * k.y();
  const double q = flex.fx * k.y() - flex.fy * k.x();
  const double hpq = std::sqrt(p * p + q * q);
  Eigen::Quaterniond q_twist = Eigen::Quaterniond::Identity();
  (*config)[2] = 0;
  if (hpq > 0) {
    (*config)[2] = std::atan2(q, p);
    // Half-angle quaternion of the direction (p, q): (cos, sin)(v2/2) is
    // proportional to (h + p, q) and to (q, h - p); take the one that does
    // not cancel.
    if (p >= 0) {
      q_twist = Eigen::Quaterniond(hpq + p, 0.0, 0.0, q);
    } else {
      q_twist = Eigen::Quaterniond(q, 0.0, 0.0, hpq - p);
    }
    q_twist.normalize();
  }
  (*config)[3] = flex.v3;

  if (!goal.has_orientation) {
    (*config)[4] = (*config)[5] = (*config)[6] = 0;
    return;
  }
  // Eqs. 5-6: q = (q(v0,v1,0) q(0,0,v2) q(0,v3,0))^-1 q_e = twist(v4) swing(v5,v6).
  const Eigen::Quaterniond q_mid = q_swing * q_twist * flex.q;
  const SwingTwistResult ts = DecomposeTwistSwing(q_mid.conjugate() * goal.orientation);
  (*config)[4] = ts.value.twist;
  (*config)[5] = ts.value.swing.x();
  (*config)[6] = ts.value.swing.y();
}

LimbSolution Fail(LimbStatus status) {
  LimbSolution s;
  s.status = status;
  s.tests = 1;
  return s;
}

}  // namespace

const char* ToString(LimbStatus status) {
  switch (status) {
    case LimbStatus::kReached: return "reached";
    case LimbStatus::kUnreachableFar: return "unreachable_far";
    case LimbStatus::kUnreachableNear: return "unreachable_near";
    case LimbStatus::kDegenerate: return "degenerate";
    case LimbStatus::kJointLimit: return "joint_limit";
    case LimbStatus::kCollision: return "collision";
    case LimbStatus::kCatchingUp: return "catching_up";
    case LimbStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

namespace {

// A reached solution outside its limits becomes kJointLimit, naming the joint.
void MarkLimits(const LimbLimits& limits, LimbSolution* sol) {
  const LimitCheck check = CheckLimits(limits, sol->config);
  if (check.ok()) return;
  sol->status = LimbStatus::kJointLimit;
  sol->joint = check.joint;
  sol->margin = check.margin;
}

}  // namespace

LimbSolution Solve(const Limb& limb, const LimbGoal& goal, double swivel,
                   const SolveOptions& options) {
  // Invalid input first. The orientation is only read (and so only checked)
  // when the goal has one.
  if (!IsFinite(goal.position) || !IsFinite(swivel) || !ValidLength(limb.upper) ||
      !ValidLength(limb.lower) || !IsFinite(limb.end_offset) ||
      (goal.has_orientation && !IsUnit(goal.orientation)) ||
      (options.check_limits && !ValidLimits(limb.limits)) || !ProportionedLimb(limb)) {
    return Fail(LimbStatus::kInvalidInput);
  }

  // The point the triangle reaches: the end joint, or for a position-only
  // effector goal the effector point itself (with its own lower side).
  // The orientation is unit only to kUnitTolerance, and Eigen's q * v takes
  // it as unit: with |q|^2 = 1 - d it gives R v - d (R v - v), R the rotation
  // of q / |q|, which moved the effector off the goal by up to 2 d
  // |end_offset| (~4e-6 |end_offset| at the tolerance; 3.2e-8 m with a 0.28 m
  // palm: corpus/ik_solve/crash-near-unit-orientation-offset-fk-miss).
  Eigen::Vector3d e = goal.position;
  if (goal.for_effector && goal.has_orientation) {
    e -= goal.orientation.normalized() * limb.end_offset;
  }
  const bool effector_point =
      goal.for_effector && !goal.has_orientation && !limb.end_offset.isZero(0.0);

  // Work in units of upper + lower: the triangle's squares then neither
  // overflow nor underflow at any scale, and a scaled problem gives the same
  // joint values.
  const double unit = limb.upper + limb.lower;
  const double to_unit = 1.0 / unit;
  e *= to_unit;
  if (!(unit >= kMinUnit && unit <= kMaxUnit) || !IsFinite(e)) {
    return Fail(LimbStatus::kInvalidInput);  // beyond what the solve can represent
  }
  const double d1 = limb.upper * to_unit;
  const double d2 = limb.lower * to_unit;
  EffectorLink link{};
  double side = d2;
  double reach_max = d1 + d2;
  double reach_min = std::abs(d1 - d2);
  if (effector_point) {
    link = MakeEffectorLink(d1, d2, limb.end_offset * to_unit);
    side = link.length;
    reach_max = link.reach_max;
    reach_min = link.reach_min;
  }

  // Degenerate: no direction n, or no u (e on the y axis; paper "Swivel Angle").
  const double scale = d1 + side;
  double len = e.norm();
  if (!(len < kHuge)) len = e.stableNorm();  // the square overflowed
  if (!(len > kDegenerateTolerance * scale)) return Fail(LimbStatus::kDegenerate);
  const Eigen::Vector3d n = e * (1.0 / len);
  Eigen::Vector3d u, v;
  if (!SwivelBasis(n, IsMirrored(limb.kind), &u, &v)) return Fail(LimbStatus::kDegenerate);

  // Reach, and the closest pose when asked for. Margins are in metres.
  LimbSolution sol;
  sol.tests = 1;
  sol.swivel = swivel;
  sol.status = LimbStatus::kReached;
  double len_used = std::min(std::max(len, reach_min), reach_max);
  bool folded = false;
  if (len > reach_max + kReachSlack * scale) {
    sol.status = LimbStatus::kUnreachableFar;
    // A goal near DBL_MAX is farther than a double holds in metres: saturate.
    sol.margin = std::min((len - reach_max) * unit, std::numeric_limits<double>::max());
    len_used = reach_max;
  } else if (len < reach_min - kReachSlack * scale) {
    sol.status = LimbStatus::kUnreachableNear;
    sol.margin = (reach_min - len) * unit;
    folded = true;
  }
  if (sol.status != LimbStatus::kReached && !options.closest_if_unreachable) {
    sol.config.setZero();
    return sol;
  }

  Flexion flex;
  if (effector_point) {
    double v3 = 0;
    if (sol.status == LimbStatus::kUnreachableFar) {
      v3 = -link.gamma;  // the longest reach: cos(v3 + gamma) = 1
    } else if (folded) {
      v3 = FoldLimit(limb.limits);
    } else {
      v3 = EffectorFlexionAngle(link, len_used);
    }
    flex = EffectorFlexion(link, v3);
    SolveFromTriangle(n, u, v, EffectorBaseAngle(d1, flex), flex, swivel, goal,
                      &sol.config);
  } else {
    if (folded) {
      // Folded to the flexion limit: the end lies on the goal ray at the
      // distance eq. 2 gives for that flexion.
      const double half = 0.5 * FoldLimit(limb.limits);
      const double ch = std::cos(half);
      len_used = std::sqrt((d1 - d2) * (d1 - d2) + 4.0 * d1 * d2 * ch * ch);
    }
    const Triangle t = MakeTriangle(d1, d2, len_used);
    flex = PlainFlexion(t);
    SolveFromTriangle(n, u, v, PlainBaseAngle(d1, d2, flex), flex, swivel, goal, &sol.config);
  }

  if (!IsFinite(sol.config) || !IsFinite(sol.margin)) {
    // Only for an end_offset some 1e150 limb lengths long (its squares
    // overflow): refuse rather than return NaN.
    return Fail(LimbStatus::kInvalidInput);
  }
  // The twists are angles; each is returned as its alias within its range
  // (atan2's pi is -pi in a range [-pi, 0], and which of the two atan2 gives
  // at the cut is rounding: corpus/ik_solve/crash-twist-at-pi-*).
  sol.config[2] = TwistInRange(limb.limits.base_twist, sol.config[2]);
  sol.config[4] = TwistInRange(limb.limits.mid_twist, sol.config[4]);
  if (sol.status == LimbStatus::kReached && options.check_limits) {
    MarkLimits(limb.limits, &sol);
  }
  return sol;
}

namespace {

// SwivelFromMid, and for SwivelOf the normal of the limb's plane (the plane
// of base, mid and end joints): when given, the part of mid normal to n is
// projected into that plane. n comes from the end joint, which FK forms as
// mid + the lower bone: near the base (|end| far below upper + lower) that
// sum cancels, so n carries FK's rounding de ~ eps (upper + lower) over |end|
// in angle. The part of mid normal to n moves by |mid.n| times that, against
// its length r: SwivelOf was off by |mid.n| |de| / (|end| r), 4.3e-4 rad at
// |end| = 1.9e-9, r = 3.1e-4 and a 0.74 upper bone
// (corpus/ik_solve/crash-swivelof-near-base-at-the-fold). The plane comes
// from the configuration's rotations, with no cancellation, and holds mid and
// end: n's error within it only moves mid's part normal to n along itself, so
// the projection leaves n's turn of u (eq. 1), ~|de| / |end| over n's distance
// from y (1e-6 rad there).
bool Swivel(const Limb& limb, const Eigen::Vector3d& end, const Eigen::Vector3d& mid,
            const Eigen::Vector3d* plane_normal, double* swivel) {
  if (!IsFinite(end) || !IsFinite(mid)) return false;
  const double scale = std::abs(limb.upper) + std::abs(limb.lower);
  const double len = end.norm();
  if (!(len > kDegenerateTolerance * scale)) return false;
  const Eigen::Vector3d n = end / len;
  Eigen::Vector3d u, v;
  if (!SwivelBasis(n, IsMirrored(limb.kind), &u, &v)) return false;
  // Inverse of eq. 1: the part of m normal to n is r (u cos phi + v sin phi).
  Eigen::Vector3d w = mid - mid.dot(n) * n;
  if (!(w.norm() > kDegenerateTolerance * scale)) return false;
  if (plane_normal != nullptr) w -= w.dot(*plane_normal) * *plane_normal;
  *swivel = std::atan2(w.dot(v), w.dot(u));
  return true;
}

}  // namespace

Limb LimbWithWrist(const Limb& limb, const Eigen::Vector3d& wrist) {
  Limb turned = limb;
  turned.end_offset = TwistQuat(wrist.x()) * (SwingQuat(Eigen::Vector2d(wrist.y(), wrist.z())) *
                                              limb.end_offset);
  return turned;
}

LimbSolution SolveWithWrist(const Limb& limb, const LimbGoal& goal, const Eigen::Vector3d& wrist,
                            double swivel, const SolveOptions& options) {
  if (!IsFinite(wrist)) return Fail(LimbStatus::kInvalidInput);
  LimbGoal position_only = goal;
  position_only.has_orientation = false;
  position_only.for_effector = true;
  SolveOptions unchecked = options;
  unchecked.check_limits = false;
  LimbSolution sol = Solve(LimbWithWrist(limb, wrist), position_only, swivel, unchecked);
  if (sol.status == LimbStatus::kInvalidInput || sol.status == LimbStatus::kDegenerate) return sol;
  if (sol.status != LimbStatus::kReached && !options.closest_if_unreachable) return sol;
  sol.config[4] = TwistInRange(limb.limits.mid_twist, wrist.x());
  sol.config[5] = wrist.y();
  sol.config[6] = wrist.z();
  if (sol.status == LimbStatus::kReached && options.check_limits) {
    if (!ValidLimits(limb.limits)) return Fail(LimbStatus::kInvalidInput);
    MarkLimits(limb.limits, &sol);
  }
  return sol;
}

bool SwivelFromMid(const Limb& limb, const Eigen::Vector3d& end, const Eigen::Vector3d& mid,
                   double* swivel) {
  return Swivel(limb, end, mid, nullptr, swivel);
}

bool SwivelOf(const Limb& limb, const LimbConfig& config, double* swivel) {
  const LimbPose pose = ForwardKinematics(limb, config);
  // Both bones lie in the base frame's x-z plane (eq. 2's flexion is about
  // its y), so its y is the limb plane's normal, free of the cancellation.
  const Eigen::Vector3d normal = pose.base_rotation * Eigen::Vector3d::UnitY();
  return Swivel(limb, pose.end, pose.mid, &normal, swivel);
}

}  // namespace reach
