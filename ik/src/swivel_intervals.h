// The swivel intervals where the joint limits can hold (beyond the paper):
// per-joint valid sets of one goal, from closed forms of Solve's stages
// (swivel_intervals.cc says how), so that the search skips the rest.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "reach/ik/limb.h"
#include "reach/ik/limits.h"
#include "reach/ik/solve.h"
#include "reach/ik/swivel_search.h"

#include "swivel_interval_set.h"
#include "twist_range.h"

namespace reach::ik_detail {

// a + b cos(phi) + c sin(phi), scalar and vector.
struct Trig {
  double a = 0, b = 0, c = 0;
  double At(double cs, double sn) const { return a + b * cs + c * sn; }
};
struct TrigVec {
  Eigen::Vector3d a, b, c;
  Trig Component(int i) const { return Trig{a[i], b[i], c[i]}; }
};

// A twist's closed form and the solver's value differ by rounding (a few
// 1e-16 rad). Where the twist runs along its bound (a leg's goal in its x-z
// plane with v3 = pi/2 has v2 = 0 at every swivel, on a bound of 0) the two
// noises have unrelated signs and their crossings of the bound are anywhere:
// no pad in phi covers that, so the sets take each bound this much wider, in
// value (a bound met with slope s then moves by only kTwistSlack / s in phi).
inline constexpr double kTwistSlack = 1e-12;  // rad

// A twist range taken kTwistSlack narrower, for a test without atan2 of
// whether a twist of direction (den, num) is surely within it, read as
// CheckLimits reads the range. On an arc [t0, t0 + w] the turn d = v - t0
// has sin(d) ~ after0 and sin(w - d) ~ before1 below.
struct TwistArc {
  TwistRangeKind kind = TwistRangeKind::kLinear;
  double t0 = 0, t1 = -1;                 // the narrower bounds
  double c0 = 1, s0 = 0, c1 = 1, s1 = 0;  // their directions
  double cm = 1, sm = 0;                  // the direction of the arc's middle

  static TwistArc Of(const Range& r) {
    TwistArc a;
    a.kind = KindOf(r);
    a.t0 = r.min + kTwistSlack;
    a.t1 = r.max - kTwistSlack;
    if (a.kind == TwistRangeKind::kArc && a.t1 >= a.t0) {
      a.c0 = std::cos(a.t0), a.s0 = std::sin(a.t0);
      a.c1 = std::cos(a.t1), a.s1 = std::sin(a.t1);
      const double mid = 0.5 * (a.t0 + a.t1);
      a.cm = std::cos(mid), a.sm = std::sin(mid);
    }
    return a;
  }
  bool Holds(double den, double num) const {
    switch (kind) {
      case TwistRangeKind::kWhole: return true;
      case TwistRangeKind::kLinear: {
        const double v = std::atan2(num, den);
        return v >= t0 && v <= t1;
      }
      case TwistRangeKind::kArc: break;
    }
    const double w = t1 - t0;
    if (!(w >= 0)) return false;
    const double after0 = c0 * num - s0 * den;
    const double before1 = s1 * den - c1 * num;
    // Up to pi wide: d in [0, pi] and w - d in [0, pi], and d within pi / 2
    // of w / 2 (which rules out d = pi for w = 0). Wider: not within the
    // complement, the open arc from t1 to t0, narrower than pi.
    if (w <= kPi) return after0 >= 0 && before1 >= 0 && cm * den + sm * num >= 0;
    return !(after0 < 0 && before1 < 0);
  }
};

struct LimitSets {
  SwivelIntervalSet base_swing, base_twist, mid_twist, end_swing;
  // Where sets keep swivels unanalysed (PastCap): the base swing past the
  // cap keeps v2..v6, the end swing past it v4. A later joint's set there
  // proves the pose out of limits, but not which joint CheckLimits names first.
  SwivelIntervalSet base_kept, end_kept;
  bool mid_flexion_ok = true;

  // The closed forms again, to tell at one swivel whether a joint is surely
  // within its limit, by more than Solve's rounding (the sets are taken a
  // hair wider, so that a value on its bound is in them): only then is a
  // later joint the one CheckLimits names first. Set where analysed.
  struct Forms {
    bool base = false;     // base swing and twist (and the flexion) analysed
    TrigVec base_p;        // the mid direction
    double base_irx2 = 0, base_iry2 = 0;  // 1 / r^2 of the semi-axes kSwingSlack narrower
    double base_z_in = 2;  // pz above this: within the narrower circle of rmin
    Trig base_num, base_den;
    TwistArc base_arc;
    bool flexion_in = false;  // Solve's v3, the same at every swivel, within limits
    bool mid_fixed = false;   // position-only: v4 = its alias of 0 at every swivel
    bool mid_fixed_in = false;
    bool mid = false;  // oriented: the mid twist analysed
    Trig mid_num, mid_den;
    TwistArc mid_arc;
  } forms;

  // Whether every joint before `joint` (in v0..v6 order) is surely within
  // its limit at phi.
  bool EarlierSurelyWithin(LimbJoint joint, double phi) const;

  // The first joint (in CheckLimits' v0..v6 order) that the sets prove
  // violated at phi, or kNone (also when they cannot tell which joint).
  LimbJoint Classify(double phi) const {
    if (!base_swing.Contains(phi)) return LimbJoint::kBaseSwing;
    if (!base_twist.Contains(phi)) return LimbJoint::kBaseTwist;
    if (base_kept.Contains(phi)) return LimbJoint::kNone;
    if (!mid_flexion_ok) return LimbJoint::kMidFlexion;
    if (!mid_twist.Contains(phi)) return LimbJoint::kMidTwist;
    if (end_kept.Contains(phi)) return LimbJoint::kNone;
    if (!end_swing.Contains(phi)) return LimbJoint::kEndSwing;
    return LimbJoint::kNone;
  }

  void Intersection(SwivelIntervalSet* out) const {
    if (!mid_flexion_ok) {
      out->count = 0;
      return;
    }
    Intersect(base_swing, base_twist, out);
    Intersect(*out, mid_twist, out);
    Intersect(*out, end_swing, out);
  }
};

// The sets for a goal that Solve reached (within limits or not) in `at`, its
// solution at swivel at.swivel. Mirrors Solve's stages in closed form. The
// flexion (the same at every swivel) and the orbit circle's cos/sin of the
// angle at the base are read from `at` itself rather than recomputed: near
// full extension the triangle's sine comes from a square root, where one
// rounding of |e| moves it by ~1e-8, and the sets must describe Solve's own
// poses. Anything not analysed keeps the whole range, which is always safe.
void ComputeLimitSets(const Limb& limb, const LimbGoal& goal, const LimbSolution& at, double lo,
                      double hi, LimitSets* sets);

}  // namespace reach::ik_detail
