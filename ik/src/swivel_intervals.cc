// The swivel intervals where the joint limits can hold (swivel_intervals.h).
//
// The interval maths. For a fixed goal the end position e, the flexion v3 and
// the orbit circle of eq. 1 do not depend on phi; with w = u cos(phi) +
// v sin(phi) (unit, normal to n) the base frame after swing and twist is
//   B(phi) = [ sin(a) n - cos(a) w,  w x n,  cos(a) n + sin(a) w ]
// (columns x, y, z; a = the angle at the base): z goes to the mid joint
// (eq. 3) and x to the part of e normal to it (eq. 4 turns f, which lies in
// the x-z plane, onto e). Every entry of B, and so of the mid-to-end rotation
// M = R_y(v3)^T B^T Q_e = twist(v4) swing(v5, v6) (eqs. 5-6), is of the form
// a + b cos(phi) + c sin(phi). Then
//   v2 = atan2(B10 - B01, B00 + B11) and v4 = atan2(M10 - M01, M00 + M11)
// (the twist of a rotation R: tan(t) = 2 qw qz / (qw^2 - qz^2)), so a twist
// crosses its bound t where (R10 - R01) cos(t) - (R00 + R11) sin(t) = 0: a
// first-order trigonometric polynomial, solved exactly. A swing taking z to
// the unit vector p has angle b = acos(pz) and 2D axis-angle
// (b / sin b) (-py, px), so eq. 7 holds iff
//   G = py^2 / rx^2 + px^2 / ry^2 - K(pz) <= 0,   K(z) = (sin b / b)^2,
// with p the base frame's z column (the mid direction) for the base swing and
// (-M20, -M21, M22) for the end swing (M^T z = swing^T z). G is smooth but
// not polynomial; its roots are bracketed on cells certified by a bound on
// G'' and refined by bracketed Newton steps (see ScanBand). v3 is the same at
// every swivel (it is taken from Solve itself); for a position-only effector
// goal eq. 4's f has a y part, which shifts v2 by -atan2(fy, fx). Past a
// swing of kBetaCap (3 rad) the twists lose their conditioning (PastCap):
// there the joints after that swing are kept, not analysed.
#include "swivel_intervals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>

#include "reach/ik/assert.h"
#include "reach/ik/math.h"
#include "reach/ik/swing_twist.h"

#include "effector_link.h"

namespace reach {
namespace ik_detail {
namespace {

// ---------------------------------------------------------------------------
// Matrices of the same form, and trigonometric polynomials' roots.

struct TrigMat {
  Eigen::Matrix3d a, b, c;
  Trig Entry(int i, int j) const { return Trig{a(i, j), b(i, j), c(i, j)}; }
};

Trig Combine(const Trig& x, double kx, const Trig& y, double ky) {
  return Trig{kx * x.a + ky * y.a, kx * x.b + ky * y.b, kx * x.c + ky * y.c};
}

constexpr double kTwoPi = 2.0 * kPi;

// Search ranges up to this wide are analysed (a wider one repeats poses).
constexpr double kMaxAnalysedRange = 4.0 * kPi;
// Enough for the roots of four trig polynomials over kMaxAnalysedRange.
constexpr int kMaxEvents = 32;

struct Events {
  std::array<double, kMaxEvents> x{};
  int count = 0;
  bool overflow = false;
  void Add(double v) {
    if (count == kMaxEvents) {
      overflow = true;
    } else {
      x[static_cast<size_t>(count++)] = v;
    }
  }
};

// Adds the roots of t(phi) = 0 within (lo, hi).
void AddRoots(const Trig& t, double lo, double hi, Events* ev) {
  const double r = std::sqrt(t.b * t.b + t.c * t.c);
  if (!(r > 0)) return;  // constant
  const double ratio = -t.a / r;
  if (!(std::abs(ratio) <= 1.0)) return;
  const double delta = std::atan2(t.c, t.b);
  const double psi = std::acos(ratio);  // r cos(phi - delta) = -a
  for (const double root : {delta + psi, delta - psi}) {
    for (double x = root + kTwoPi * std::ceil((lo - root) / kTwoPi); x < hi; x += kTwoPi) {
      if (x > lo) ev->Add(x);
    }
  }
}

// The valid set of a constraint whose validity can only change at the events:
// each segment between consecutive events is classified at its midpoint.
template <typename Valid>
void FromEvents(double lo, double hi, Events* ev, const Valid& valid, SwivelIntervalSet* out) {
  out->count = 0;
  std::sort(ev->x.begin(), ev->x.begin() + ev->count);
  double x0 = lo;
  for (int i = 0; i <= ev->count; ++i) {
    const double x1 = i < ev->count ? ev->x[static_cast<size_t>(i)] : hi;
    if (x1 < x0 || (x1 == x0 && i < ev->count)) continue;
    if (valid(0.5 * (x0 + x1), x0, x1, out)) Append(out, x0, x1);
    x0 = x1;
  }
}

// ---------------------------------------------------------------------------
// Twist constraints (v2, v4): v = atan2(num, den) on the arc of `range`.

void TwistSet(const Trig& num, const Trig& den, const Range& range, double lo, double hi,
              SwivelIntervalSet* out) {
  // Read as CheckLimits reads it (limits.h TwistInRange): every angle, an
  // arc, or (a bound beyond kMaxTwistAngle) [min, max] as it is, of which
  // only the part within [-pi, pi] is ever met.
  const ik_detail::TwistRangeKind kind = ik_detail::KindOf(range);
  const bool arc = kind == ik_detail::TwistRangeKind::kArc;
  double t0 = range.min - kTwistSlack;
  double t1 = range.max + kTwistSlack;
  if (kind == ik_detail::TwistRangeKind::kWhole || (arc && t1 - t0 >= kTwoPi)) {
    return Whole(lo, hi, out);
  }
  if (!arc) {
    t0 = std::max(t0, -kPi);
    t1 = std::min(t1, kPi);
    if (t0 <= -kPi && t1 >= kPi) return Whole(lo, hi, out);
  }
  if (t0 > t1) {
    out->count = 0;
    return;
  }
  // The value crosses a bound t where sin(v - t) = 0 (and at t + pi, an
  // event too many); the cut at pi is no crossing on an arc.
  Events ev;
  for (const double t : {t0, t1}) {
    AddRoots(Combine(num, std::cos(t), den, -std::sin(t)), lo, hi, &ev);
  }
  if (ev.overflow) return Whole(lo, hi, out);
  FromEvents(lo, hi, &ev,
             [&](double phi, double, double, SwivelIntervalSet*) {
               const double cs = std::cos(phi), sn = std::sin(phi);
               const double v = std::atan2(num.At(cs, sn), den.At(cs, sn));
               if (!arc) return v >= t0 && v <= t1;
               double turn = std::fmod(v - t0, kTwoPi);  // from t0, in [0, 2 pi)
               if (turn < 0) turn += kTwoPi;
               return turn <= t1 - t0;
             },
             out);
}

// ---------------------------------------------------------------------------
// Swing constraints: the swing taking z to p(phi) within the ellipse.

// Swing angles beyond kBetaCap are not analysed: K'' grows without bound
// toward the singularity at pi. Up to it (z >= cos 3, by a fine numerical
// scan of the closed forms): 0 < K'(z) <= 2/3 (the limit at z = 1) and
// |K''(z)| <= 1.41; the bounds below are rounded up.
constexpr double kBetaCap = 3.0;
constexpr double kK1 = 0.67;
constexpr double kK2 = 1.5;

// First cell width of the scan, rad, and the width below which a cell that
// cannot be certified is kept whole (valid) rather than split further.
constexpr double kFirstCell = 0.3;
constexpr double kMinCell = 1e-10;
// Evaluations of G one band may spend; the cells left when they run out are
// kept as valid. A tiny semi-axis makes l2 ~ 1 / r^2 so large that no cell
// settles and every one would be halved down to kMinCell (billions).
constexpr int kBandBudget = 4096;
// Root refinement stops at this bracket width, rad.
constexpr double kRootTolerance = 1e-12;

// G and dG/dphi at one swivel.
struct GValue {
  double x, g, d;
};

struct SwingFn {
  TrigVec p;
  double irx2, iry2;  // 1 / rx^2, 1 / ry^2
  // G of the file comment (<= 0 exactly when eq. 7 holds) and its derivative
  // Q' - K'(z) z', with K'(z) = 2 (sin b - b cos b) / b^3 (sin b = s,
  // cos b = pz for the unit p).
  GValue operator()(double phi) const {
    const double cs = std::cos(phi), sn = std::sin(phi);
    const Eigen::Vector3d q = p.a + cs * p.b + sn * p.c;
    const Eigen::Vector3d dq = cs * p.c - sn * p.b;
    const double s = std::sqrt(q.x() * q.x() + q.y() * q.y());
    const double b = std::atan2(s, q.z());
    const double k = b > 1e-8 ? s / b : 1.0;
    const double dk = b > 1e-3 ? 2.0 * (s - b * q.z()) / (b * b * b) : 2.0 / 3.0 - b * b / 15.0;
    const double g = q.y() * q.y() * irx2 + q.x() * q.x() * iry2 - k * k;
    const double d = 2.0 * (q.y() * dq.y() * irx2 + q.x() * dq.x() * iry2) - dk * dq.z();
    return GValue{phi, g, d};
  }
};

// The single root of g in the bracket [a, b] (g(a), g(b) on opposite sides
// of 0, g monotone): Newton steps kept inside the bracket, bisection when a
// step leaves it, and a step of half the tolerance across the root once
// Newton has converged, so that the bracket itself closes. Returns the final
// bracket's end on the side where g > 0 (the invalid side): the valid set
// keeps the whole bracket.
double RefineRoot(const SwingFn& g, GValue a, GValue b) {
  const bool a_valid = a.g <= 0;
  GValue x = std::abs(a.g) < std::abs(b.g) ? a : b;
  for (int it = 0; it < 100 && b.x - a.x > kRootTolerance; ++it) {
    double xn = x.d != 0 ? x.x - x.g / x.d : a.x - 1.0;
    if (std::abs(xn - x.x) < 0.5 * kRootTolerance) {
      xn = x.x + (x.x - a.x < b.x - x.x ? 0.5 : -0.5) * kRootTolerance;
    }
    if (!(xn > a.x && xn < b.x)) xn = 0.5 * (a.x + b.x);
    x = g(xn);
    if ((x.g <= 0) == a_valid) {
      a = x;
    } else {
      b = x;
    }
  }
  return a_valid ? b.x : a.x;
}

// Valid parts of [a, b], a segment where the swing angle stays within the
// analysed band (so |G''| <= l2 there), appended to `out` in order. With G
// and G' at both ends of a cell of width h, Taylor's bound gives
//   G(x0 + t) >= G0 + G0' t - l2 t^2 / 2   and   G'(x0 + t) >= G0' - l2 t
// (and the same from x1). A cell is settled when
//  - G keeps one sign: the two quadratic bounds, each over its half of the
//    cell, stay on the side of G0 and G1 (a concave bound's minimum over an
//    interval is at an end), or
//  - G changes sign once: G0 and G1 on opposite sides and G0', G1' of the
//    same sign with |G0' + G1'| > l2 h (then G' cannot vanish in between:
//    the two linear bounds cross above zero);
// else it is halved. Cells narrower than kMinCell, and all that are left once
// kBandBudget evaluations are spent, are kept as valid.
void ScanBand(const SwingFn& g, double a, double b, double l2, SwivelIntervalSet* out) {
  struct Cell {
    GValue lo, hi;
  };
  // One sign over the cell, judged from the sign of v.g at both ends.
  auto one_sign = [l2](const GValue& lo, const GValue& hi) {
    const double half = 0.5 * (hi.x - lo.x);
    const double slack = 0.5 * l2 * half * half;
    const double sign = lo.g > 0 ? 1.0 : -1.0;
    // Lower bounds of sign * G at the middle, from each end.
    const double from_lo = sign * lo.g + half * sign * lo.d - slack;
    const double from_hi = sign * hi.g - half * sign * hi.d - slack;
    return sign * lo.g > 0 && sign * hi.g > 0 && from_lo > 0 && from_hi > 0;
  };
  constexpr int kStack = 64;
  std::array<Cell, kStack> stack;
  const int cells = std::max(1, static_cast<int>(std::ceil((b - a) / kFirstCell)));
  const double width = (b - a) / cells;
  if (!std::isfinite(l2) || cells > kBandBudget) return Append(out, a, b);
  int budget = kBandBudget;
  GValue lo = g(a);
  for (int i = 1; i <= cells; ++i) {
    if (budget <= 0) return Append(out, lo.x, b);
    --budget;
    const GValue hi = g(i == cells ? b : a + i * width);
    int top = 0;
    stack[static_cast<size_t>(top++)] = Cell{lo, hi};
    while (top > 0) {
      const Cell c = stack[static_cast<size_t>(--top)];
      const double h = c.hi.x - c.lo.x;
      const bool v0 = c.lo.g <= 0, v1 = c.hi.g <= 0;
      if (v0 == v1 && one_sign(c.lo, c.hi)) {
        if (v0) Append(out, c.lo.x, c.hi.x);
        continue;
      }
      if (v0 != v1 && c.lo.d * c.hi.d > 0 && std::abs(c.lo.d + c.hi.d) > l2 * h) {
        const double root = RefineRoot(g, c.lo, c.hi);
        if (v0) {
          Append(out, c.lo.x, root);
        } else {
          Append(out, root, c.hi.x);
        }
        continue;
      }
      if (h < kMinCell || top + 2 > kStack || budget <= 0) {
        Append(out, c.lo.x, c.hi.x);
        continue;
      }
      --budget;
      const GValue mid = g(0.5 * (c.lo.x + c.hi.x));
      stack[static_cast<size_t>(top++)] = Cell{mid, c.hi};  // right half later
      stack[static_cast<size_t>(top++)] = Cell{c.lo, mid};
    }
    lo = hi;
  }
}

// The swing's closed form p(phi) and the solver's swing (v0, v1 or v5, v6)
// differ by rounding: a few ulps of p's entries, so a few 1e-16 rad in the
// swing angle b and a relative error of a few eps / b in G. Where the swing
// runs along the ellipse (the mid direction and the end's swing are the same
// at every swivel at full reach, and sit on the bound) G is that rounding at
// every phi, of either sign: no pad in phi covers it. So the sets take each
// semi-axis kSwingSlack wider, as the twist sets take their bounds
// (kTwistSlack): G on the bound then has 2 kSwingSlack / r of K to spare,
// ~1000 times its rounding, and a bound met with slope s moves by only
// ~kSwingSlack / s in phi. (A semi-axis below ~1e-12 becomes mostly slack.)
constexpr double kSwingSlack = 1e-12;  // rad
// In z = cos b that slack is only sin(b) kSwingSlack, below pz's own rounding
// (a few eps) for b < 1e-3: the band's outer end is taken this much lower in
// z (1.3e-14 rad past kBetaCap at most), so that a swing at rmax, a circle's
// included, is judged by G (b from atan2, accurate), not by pz's rounding
// against cos(rmax).
constexpr double kSwingZSlack = 8 * std::numeric_limits<double>::epsilon();

void SwingSet(const TrigVec& p, const SwingEllipse& limit, double lo, double hi,
              SwivelIntervalSet* out) {
  const double rx = limit.rx + kSwingSlack, ry = limit.ry + kSwingSlack;
  const double rmin = std::min(rx, ry);
  const double rmax = std::max(rx, ry);
  if (!(limit.rx > 0 && limit.ry > 0) || !IsFinite(rmax) || rmin >= kBetaCap) {
    return Whole(lo, hi, out);
  }
  const double rcap = std::min(rmax, kBetaCap);
  // Swing angle b = acos(pz): b <= rmin is inside the ellipse, b > rmax
  // outside; only the band between needs G. Past kBetaCap the set is kept
  // (conservatively) unless the whole ellipse lies within the cap.
  const double z_in = std::cos(rmin);
  const double z_cap = std::cos(rcap) - kSwingZSlack;
  const bool beyond_cap_invalid = rmax <= kBetaCap;
  const Trig z = p.Component(2);
  Events ev;
  AddRoots(Trig{z.a - z_in, z.b, z.c}, lo, hi, &ev);
  AddRoots(Trig{z.a - z_cap, z.b, z.c}, lo, hi, &ev);
  if (ev.overflow) return Whole(lo, hi, out);

  SwingFn g{p, 1.0 / (rx * rx), 1.0 / (ry * ry)};
  // |G''| <= 2 (pn^2 + pn) / rmin^2 + K'' zn^2 + K' zn over phi, with
  // |p_xy| <= 1, |p'|, |p''| <= pn (the largest singular value of [b c]) and
  // |pz'|, |pz''| <= zn; 1% margin for p being unit only to rounding.
  const double bb = p.b.squaredNorm(), cc = p.c.squaredNorm(), bc = p.b.dot(p.c);
  const double half_diff = 0.5 * (bb - cc);
  const double pn = std::sqrt(0.5 * (bb + cc) + std::sqrt(half_diff * half_diff + bc * bc));
  const double zn = std::sqrt(p.b.z() * p.b.z() + p.c.z() * p.c.z());
  const double l2 =
      1.01 * (2.0 * (pn * pn + pn) / (rmin * rmin) + kK2 * zn * zn + kK1 * zn);
  FromEvents(lo, hi, &ev,
             [&](double phi, double x0, double x1, SwivelIntervalSet* set) {
               const Eigen::Vector3d q =
                   p.a + std::cos(phi) * p.b + std::sin(phi) * p.c;
               if (q.z() >= z_in) return true;
               if (q.z() < z_cap) return !beyond_cap_invalid;
               if (x1 > x0) {
                 ScanBand(g, x0, x1, l2, set);
                 return false;  // already appended
               }
               return g(phi).g <= 0;
             },
             out);
}

// Where the swing of a rotation R (z to the column p, pz = cos b) is past
// kBetaCap, what follows it is not analysed. R's twist has the closed form
// (R10 - R01, R00 + R11) = (4 qw qz, 2 (qw^2 - qz^2)), qw^2 + qz^2 =
// cos^2(b / 2), which falls to the rounding of R's entries as b nears pi,
// while the solver's quaternion still resolves a twist that turns by up to
// pi within 1e-8 rad of phi. And the base swing's axis (-my, mx) / |m_xy| is
// only known to ~eps / sin(b) (m's rounding over its small x-y part), while
// a swing near pi about an axis turned by d turns the frame by ~2 d: the
// solver's base frame, and v4..v6 with it, leave the closed forms by that
// and more (1.2e-10 rad at b = pi - 2e-5 with an earlier solve.cc).
void PastCap(const Trig& pz, double lo, double hi, SwivelIntervalSet* out) {
  constexpr double z_cap = -0.98999249660044542;  // cos(kBetaCap)
  out->count = 0;
  if (pz.a - std::sqrt(pz.b * pz.b + pz.c * pz.c) >= z_cap) return;  // never past it
  Events ev;
  AddRoots(Trig{pz.a - z_cap, pz.b, pz.c}, lo, hi, &ev);
  if (ev.overflow) return Whole(lo, hi, out);
  FromEvents(lo, hi, &ev,
             [&](double phi, double, double, SwivelIntervalSet*) {
               return pz.At(std::cos(phi), std::sin(phi)) < z_cap;
             },
             out);
}

}  // namespace

// ---------------------------------------------------------------------------
// The per-joint valid sets of one goal.

bool LimitSets::EarlierSurelyWithin(LimbJoint joint, double phi) const {
  const int last = static_cast<int>(joint);
  if (last <= static_cast<int>(LimbJoint::kBaseSwing)) return true;
  if (!forms.base) return false;
  const double cs = std::cos(phi), sn = std::sin(phi);
  const Eigen::Vector3d q = forms.base_p.a + cs * forms.base_p.b + sn * forms.base_p.c;
  if (!(q.z() >= forms.base_z_in)) {
    // Between the circles: G of the narrower ellipse (SwingFn) below 0; not
    // analysed past kBetaCap.
    if (!(q.z() > std::cos(kBetaCap))) return false;
    const double s = std::sqrt(q.x() * q.x() + q.y() * q.y());
    const double b = std::atan2(s, q.z());
    const double k = b > 1e-8 ? s / b : 1.0;
    const double g = q.y() * q.y() * forms.base_irx2 + q.x() * q.x() * forms.base_iry2 - k * k;
    if (!(g < 0)) return false;
  }
  if (last <= static_cast<int>(LimbJoint::kBaseTwist)) return true;
  if (!forms.base_arc.Holds(forms.base_den.At(cs, sn), forms.base_num.At(cs, sn))) return false;
  if (last <= static_cast<int>(LimbJoint::kMidFlexion)) return true;
  if (!forms.flexion_in) return false;
  if (last <= static_cast<int>(LimbJoint::kMidTwist)) return true;
  if (forms.mid_fixed) return forms.mid_fixed_in;
  return forms.mid && forms.mid_arc.Holds(forms.mid_den.At(cs, sn), forms.mid_num.At(cs, sn));
}

// The frame of eq. 1 is ill-conditioned near the base y axis (u turns by
// ~1 ulp / h per ulp of n, h the distance of n from the axis); closer than
// this the sets are not computed (kept whole).
constexpr double kMinAxisDistance = 1e-4;

// The orbit frame of eq. 1 at `at`, as Solve forms it: false where it is
// not analysed (a degenerate goal, too near the base y axis, or `at` not of
// eq. 1's form), and the sets then stay whole.
struct OrbitFrame {
  Eigen::Vector3d n, u, v;  // the base-goal axis and the swivel's zero and quarter turn
  double ca = 1, sa = 0;    // cos and sin of the angle at the base
  double cf = 1, sf = 0;    // eq. 4's f direction (1, 0 for the plain limb)
};

bool OrbitFrameOf(const Limb& limb, const LimbGoal& goal, const LimbSolution& at, double v3,
                  OrbitFrame* frame) {
  // The point the triangle reaches, as in Solve.
  Eigen::Vector3d e = goal.position;
  if (goal.for_effector && goal.has_orientation) {
    e -= goal.orientation.normalized() * limb.end_offset;
  }
  const bool effector_point =
      goal.for_effector && !goal.has_orientation && !limb.end_offset.isZero(0.0);
  // Eq. 4's f, up to a positive factor: (1, 0) for the plain limb; for a
  // position-only effector the mid-to-effector link w turned by v3, from the
  // same link in the same units as Solve's, so that its sign is Solve's
  // where it is a rounding (effector_link.h).
  double fx = 1, fy = 0;
  if (effector_point) {
    const double to_unit = 1.0 / (limb.upper + limb.lower);
    const ik_detail::EffectorF f = ik_detail::EffectorFOf(
        ik_detail::MakeEffectorLink(limb.upper * to_unit, limb.lower * to_unit,
                                    limb.end_offset * to_unit),
        v3);
    fx = f.x;
    fy = f.y;
  }
  // n as Solve forms it, in units of upper + lower: in metres the squares of
  // a 1e-158 m goal are subnormal, and n came out 1e-10 short of unit, which
  // put a full-reach mid direction past a tiny swing ellipse's cap
  // (corpus/ik_solve/crash-intervals-tiny-limb-base-swing-not-unit).
  e *= 1.0 / (limb.upper + limb.lower);
  double len = e.norm();
  if (!(len < 1e150)) len = e.stableNorm();  // the square overflowed (solve.cc kHuge)
  if (!(len > 0) || !std::isfinite(len)) return false;
  const Eigen::Vector3d n = e * (1.0 / len);
  const double h = std::sqrt(n.x() * n.x() + n.z() * n.z());
  if (!(h > kMinAxisDistance)) return false;
  // Eq. 1's frame (solve.cc SwivelBasis).
  const double sign = IsMirrored(limb.kind) ? -1.0 : 1.0;
  const double ky = sign * n.y() / h;
  const Eigen::Vector3d u(ky * n.x(), -sign * h, ky * n.z());
  const Eigen::Vector3d v(-n.z() / h, 0.0, n.x() / h);
  // The mid direction of `at` is cos(a) n + sin(a) w(at.swivel) (eq. 1).
  const Eigen::Vector3d mid =
      SwingQuat(Eigen::Vector2d(at.config[0], at.config[1])) * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d w0 = std::cos(at.swivel) * u + std::sin(at.swivel) * v;
  double ca = mid.dot(n);
  double sa = mid.dot(w0);
  if (!(sa > -1e-9) || !((mid - ca * n - sa * w0).norm() < 1e-9)) return false;  // not eq. 1's form
  sa = std::max(sa, 0.0);
  const double cs_norm = std::sqrt(ca * ca + sa * sa);
  // v2 = atan2(f x g) - atan2(f): f's direction turns the base twist.
  const double fn = std::sqrt(fx * fx + fy * fy);
  if (!(fn > 0)) return false;
  *frame = OrbitFrame{n, u, v, ca / cs_norm, sa / cs_norm, fx / fn, fy / fn};
  return true;
}

// The base swing and twist sets (v0..v2) and their closed forms, and the
// flexion's, from B(phi).
void BaseSets(const LimbLimits& lim, const TrigMat& B, const OrbitFrame& f, double v3,
              double xlo, double xhi, LimitSets* sets) {
  SwingSet(TrigVec{B.a.col(2), B.b.col(2), B.c.col(2)}, lim.base_swing, xlo, xhi,
           &sets->base_swing);
  const double cf = f.cf, sf = f.sf;  // turn (den, num) of B's twist by -atan2(fy, fx)
  const Trig num2 = Combine(B.Entry(1, 0), 1.0, B.Entry(0, 1), -1.0);
  const Trig den2 = Combine(B.Entry(0, 0), 1.0, B.Entry(1, 1), 1.0);
  TwistSet(Combine(num2, cf, den2, -sf), Combine(den2, cf, num2, sf), lim.base_twist, xlo, xhi,
           &sets->base_twist);
  LimitSets::Forms& forms = sets->forms;
  forms.base = true;
  forms.base_p = TrigVec{B.a.col(2), B.b.col(2), B.c.col(2)};
  const double rx_in = lim.base_swing.rx - kSwingSlack, ry_in = lim.base_swing.ry - kSwingSlack;
  constexpr double kNoAxis = std::numeric_limits<double>::infinity();
  forms.base_irx2 = rx_in > 0 ? 1.0 / (rx_in * rx_in) : kNoAxis;
  forms.base_iry2 = ry_in > 0 ? 1.0 / (ry_in * ry_in) : kNoAxis;
  // Within the circle of the narrower rmin, by more than pz's rounding
  // (kSwingZSlack); never for a semi-axis below ~1e-7, whose cosine is 1.
  const double r_in = std::min(rx_in, ry_in);
  forms.base_z_in = r_in > 0 && r_in < kBetaCap ? std::cos(r_in) + kSwingZSlack : 2.0;
  forms.base_num = Combine(num2, cf, den2, -sf);
  forms.base_den = Combine(den2, cf, num2, sf);
  forms.base_arc = TwistArc::Of(lim.base_twist);
  forms.flexion_in = v3 >= lim.mid_flexion.min && v3 <= lim.mid_flexion.max;  // CheckLimits' test
  PastCap(B.Entry(2, 2), xlo, xhi, &sets->base_kept);
  Unite(sets->base_twist, sets->base_kept, &sets->base_twist);
}

// The mid twist and end swing sets (v4..v6) and their closed forms: fixed
// for a position-only goal, from M(phi) = R_y(v3)^T B^T Q_e otherwise.
void MidAndEndSets(const LimbLimits& lim, const LimbGoal& goal, const TrigMat& B, double v3,
                   double xlo, double xhi, LimitSets* sets) {
  LimitSets::Forms& forms = sets->forms;
  if (!goal.has_orientation) {
    // v4 = v5 = v6 = 0 at every swivel.
    const double v4_excess = TwistExcess(lim.mid_twist, 0.0);  // CheckLimits' margin
    if (!(v4_excess <= kPad)) sets->mid_twist.count = 0;
    forms.mid_fixed = true;
    forms.mid_fixed_in = v4_excess == 0;
  } else {
    const Eigen::Matrix3d ry_t =
        Eigen::AngleAxisd(v3, Eigen::Vector3d::UnitY()).toRotationMatrix().transpose();
    const Eigen::Matrix3d qe = goal.orientation.normalized().toRotationMatrix();
    TrigMat M;
    M.a = ry_t * B.a.transpose() * qe;
    M.b = ry_t * B.b.transpose() * qe;
    M.c = ry_t * B.c.transpose() * qe;
    TwistSet(Combine(M.Entry(1, 0), 1.0, M.Entry(0, 1), -1.0),
             Combine(M.Entry(0, 0), 1.0, M.Entry(1, 1), 1.0), lim.mid_twist, xlo, xhi,
             &sets->mid_twist);
    forms.mid = true;
    forms.mid_num = Combine(M.Entry(1, 0), 1.0, M.Entry(0, 1), -1.0);
    forms.mid_den = Combine(M.Entry(0, 0), 1.0, M.Entry(1, 1), 1.0);
    forms.mid_arc = TwistArc::Of(lim.mid_twist);
    PastCap(M.Entry(2, 2), xlo, xhi, &sets->end_kept);
    Unite(sets->mid_twist, sets->end_kept, &sets->mid_twist);
    Unite(sets->mid_twist, sets->base_kept, &sets->mid_twist);
    Unite(sets->end_swing, sets->base_kept, &sets->end_swing);
    const Eigen::RowVector3d sgn(-1.0, -1.0, 1.0);
    SwingSet(TrigVec{M.a.row(2).cwiseProduct(sgn).transpose(),
                     M.b.row(2).cwiseProduct(sgn).transpose(),
                     M.c.row(2).cwiseProduct(sgn).transpose()},
             lim.end_swing, xlo, xhi, &sets->end_swing);
  }
}

// The sets for a goal that Solve reached (within limits or not) in `at`, its
// solution at swivel at.swivel. Mirrors Solve's stages in closed form. The
// flexion (the same at every swivel) and the orbit circle's cos/sin of the
// angle at the base are read from `at` itself rather than recomputed: near
// full extension the triangle's sine comes from a square root, where one
// rounding of |e| moves it by ~1e-8, and the sets must describe Solve's own
// poses. Anything not analysed keeps the whole range, which is always safe.
void ComputeLimitSets(const Limb& limb, const LimbGoal& goal, const LimbSolution& at, double lo,
                      double hi, LimitSets* sets) {
  Whole(lo, hi, &sets->base_swing);
  sets->base_twist = sets->mid_twist = sets->end_swing = sets->base_swing;
  sets->base_kept.count = sets->end_kept.count = 0;
  sets->forms.base = sets->forms.flexion_in = false;
  sets->forms.mid_fixed = sets->forms.mid_fixed_in = sets->forms.mid = false;
  const LimbLimits& lim = limb.limits;
  const double v3 = at.config[3];
  sets->mid_flexion_ok = v3 >= lim.mid_flexion.min - kPad && v3 <= lim.mid_flexion.max + kPad;
  if (!(hi - lo <= kMaxAnalysedRange)) return;
  OrbitFrame f;
  if (!OrbitFrameOf(limb, goal, at, v3, &f)) return;

  // The sets are computed over the range widened by the pad, then padded and
  // cut to it: a valid set that ends within the pad outside the range (a
  // bound met at lo itself, rounded to just before it) still pads into it.
  const double xlo = lo - PadOf(lo, hi), xhi = hi + PadOf(lo, hi);

  // B(phi) = B.a + B.b cos(phi) + B.c sin(phi), columns as in the file comment.
  TrigMat B;
  B.a << f.sa * f.n, Eigen::Vector3d::Zero(), f.ca * f.n;
  B.b << -f.ca * f.u, f.u.cross(f.n), f.sa * f.u;
  B.c << -f.ca * f.v, f.v.cross(f.n), f.sa * f.v;
  BaseSets(lim, B, f, v3, xlo, xhi, sets);
  MidAndEndSets(lim, goal, B, v3, xlo, xhi, sets);
  for (SwivelIntervalSet* set : {&sets->base_swing, &sets->base_twist, &sets->mid_twist,
                                 &sets->end_swing, &sets->base_kept, &sets->end_kept}) {
    Pad(lo, hi, set);
    WrapTurns(lo, hi, set);
  }
}

}  // namespace ik_detail

LimbStatus ComputeSwivelIntervals(const Limb& limb, const LimbGoal& goal,
                                  const SwivelSearch& search, SwivelIntervalSet* out) {
  REACH_ASSERT(out != nullptr, "ComputeSwivelIntervals needs an output set");
  out->count = 0;
  if (!IsValid(search)) return LimbStatus::kInvalidInput;
  const LimbSolution sol = Solve(limb, goal, search.initial);
  if (sol.status != LimbStatus::kReached && sol.status != LimbStatus::kJointLimit) {
    return sol.status;
  }
  ik_detail::LimitSets sets;
  ik_detail::ComputeLimitSets(limb, goal, sol, search.min, search.max, &sets);
  sets.Intersection(out);
  return LimbStatus::kReached;
}

}  // namespace reach
