// libFuzzer target: reach motions (paper "Animating Reaching Motions") started,
// retargeted and evaluated with arbitrary doubles. Checks:
//   - bad input (NaN/Inf, non-unit quaternion, duration <= 0, bad Fitts law,
//     a motion doubles cannot hold: reach_motion.h's IsRepresentableMotion,
//     the library's own statement of that bound, used here rather than a
//     copy that could drift from it) is kInvalidInput and leaves the motion
//     unchanged; what it accepts (turns up to kMaxTurn, extents up to
//     DBL_MAX / kMotionCarry) must then evaluate finite;
//   - every evaluated state of an accepted motion is finite, its orientation
//     unit; before the start it is the start state, at and after the end the
//     target exactly, at rest, done;
//   - a retarget is continuous: position, velocity, acceleration, orientation
//     and angular velocity at the retarget time are those of the old motion;
//   - FittsDuration is finite and at least min_duration for a valid law.
// Input layout: one operation per leading byte (fuzz_input.h encoding).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fuzz_input.h"
#include "reach/ik/math.h"
#include "reach/ik/reach_motion.h"

namespace reach::fuzz {
namespace {

constexpr int kMaxOps = 48;

Eigen::Vector3d ReadPosition(FuzzReader& in) {
  return Eigen::Vector3d(in.Any(-2, 2), in.Any(-2, 2), in.Any(-2, 2));
}

Eigen::Quaterniond ReadOrientation(FuzzReader& in) {
  switch (in.Byte() % 4) {
    case 0: return Eigen::Quaterniond::Identity();
    case 1:  // anything, mostly not unit
      return Eigen::Quaterniond(in.Any(-1, 1), in.Any(-1, 1), in.Any(-1, 1), in.Any(-1, 1));
    default: {
      Eigen::Quaterniond q(in.Finite(-1, 1), in.Finite(-1, 1), in.Finite(-1, 1), in.Finite(-1, 1));
      return q.norm() > 1e-3 ? q.normalized() : Eigen::Quaterniond::Identity();
    }
  }
}

FittsLaw ReadLaw(FuzzReader& in) {
  FittsLaw law;
  const uint8_t mask = in.Byte();
  if (mask & 1) law.a = in.Any(0, 1);
  if (mask & 2) law.b = in.Any(0, 1);
  if (mask & 4) law.width = in.Any(0, 0.1);
  if (mask & 8) law.min_duration = in.Any(0, 1);
  return law;
}

bool ValidLaw(const FittsLaw& law) {
  return std::isfinite(law.a) && law.a >= 0 && std::isfinite(law.b) && law.b >= 0 &&
         std::isfinite(law.width) && law.width > 0 && std::isfinite(law.min_duration) &&
         law.min_duration > 0;
}

// FittsDuration accepts: a valid law, a finite D >= 0, and a duration that
// does not overflow (computed here in long double, whose range is wider).
bool FittsOk(const FittsLaw& law, double distance) {
  if (!ValidLaw(law) || !std::isfinite(distance) || distance < 0) return false;
  const long double bits = std::log2(1.0L + static_cast<long double>(distance) / law.width);
  const long double t = law.a + law.b * bits;
  return t <= static_cast<long double>(std::numeric_limits<double>::max());
}

// The duration a valid Start or Retarget uses.
double DurationOf(bool with_law, const FittsLaw& law, double duration, double distance) {
  if (!with_law) return duration;
  double t = 0;
  return FittsDuration(law, distance, &t) == ReachMotionStatus::kOk ? t : 1.0;
}

bool Same(const ReachMotion& a, const ReachMotion& b) {
  return a.start_time() == b.start_time() && a.duration() == b.duration() &&
         a.target_position() == b.target_position() &&
         a.target_orientation().coeffs() == b.target_orientation().coeffs();
}

double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

// The largest magnitude in a motion's inputs, which bounds rounding.
double Scale(const HandState& s) {
  return 1 + s.position.norm() + s.velocity.norm() + s.acceleration.norm() +
         s.angular_velocity.norm();
}

void CheckState(const ReachMotion& m, double t, const HandState& s, ReachMotionStatus status) {
  FUZZ_CHECK(status == (std::isfinite(t) ? ReachMotionStatus::kOk : ReachMotionStatus::kInvalidInput),
             "Evaluate(%.17g) gave %s", t, ToString(status));
  FUZZ_CHECK(IsFinite(s.position) && IsFinite(s.velocity) && IsFinite(s.acceleration) &&
                 IsFinite(s.orientation) && IsFinite(s.angular_velocity),
             "state at t %.17g not finite (start %.17g duration %.17g)", t, m.start_time(),
             m.duration());
  // Unit as the module defines it (IsUnit): a target orientation accepted
  // within kUnitTolerance is given back as it came at the end.
  FUZZ_CHECK(std::abs(s.orientation.norm() - 1) <= kUnitTolerance, "orientation norm %.17g",
             s.orientation.norm());
  if (std::isfinite(t) && t >= m.end_time()) {
    FUZZ_CHECK(s.done && s.position == m.target_position() && s.velocity.isZero(0) &&
                   s.acceleration.isZero(0) && s.angular_velocity.isZero(0) &&
                   s.orientation.coeffs() == m.target_orientation().coeffs(),
               "at or after the end (t %.17g, end %.17g) the hand is not at rest on the target",
               t, m.end_time());
  }
}

// A motion that was accepted: sample it, and check its ends.
void CheckMotion(FuzzReader& in, const ReachMotion& m, const HandState& start) {
  HandState s;
  CheckState(m, m.start_time(), s, m.Evaluate(m.start_time(), &s));
  const double scale = Scale(start);
  FUZZ_CHECK((s.position - start.position).norm() <= 1e-12 * scale,
             "position at the start moved by %.3g", (s.position - start.position).norm());
  FUZZ_CHECK(AngleBetween(s.orientation, start.orientation.normalized()) <= 1e-9,
             "orientation at the start off by %.3g",
             AngleBetween(s.orientation, start.orientation.normalized()));
  CheckState(m, m.end_time(), s, m.Evaluate(m.end_time(), &s));
  for (int i = 0; i < 3; ++i) {
    const double t = m.start_time() + m.duration() * in.Any(-0.2, 1.2);
    CheckState(m, t, s, m.Evaluate(t, &s));
  }
}

}  // namespace
}  // namespace reach::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace reach;
  using namespace reach::fuzz;
  FuzzReader in(data, size);
  ReachMotion m;
  HandState s;
  CheckState(m, 0, s, m.Evaluate(0, &s));

  for (int op = 0; op < kMaxOps && !in.empty(); ++op) {
    const ReachMotion before = m;
    switch (in.Byte() % 5) {
      case 0:
      case 1: {  // start from rest
        const double t0 = in.Any(-1, 10);
        const Eigen::Vector3d from = ReadPosition(in), to = ReadPosition(in);
        const Eigen::Quaterniond qf = ReadOrientation(in), qt = ReadOrientation(in);
        const bool with_law = in.Bool();
        const FittsLaw law = ReadLaw(in);
        const double duration = in.Any(0, 2);
        const ReachMotionStatus st = with_law ? m.Start(t0, from, qf, to, qt, law)
                                              : m.Start(t0, from, qf, to, qt, duration);
        FUZZ_TRACE("Start(%a, from (%a %a %a) q (%a %a %a %a), to (%a %a %a) q (%a %a %a %a), "
                   "%s %a %a %a %a) = %s\n",
                   t0, from.x(), from.y(), from.z(), qf.w(), qf.x(), qf.y(), qf.z(), to.x(),
                   to.y(), to.z(), qt.w(), qt.x(), qt.y(), qt.z(),
                   with_law ? "law" : "duration", with_law ? law.a : duration, law.b, law.width,
                   law.min_duration, ToString(st));
        const bool valid = std::isfinite(t0) && IsFinite(from) && IsFinite(to) && IsUnit(qf) &&
                           IsUnit(qt) &&
                           (with_law ? FittsOk(law, (to - from).norm())
                                     : std::isfinite(duration) && duration > 0) &&
                           IsRepresentableMotion(
                               t0, DurationOf(with_law, law, duration, (to - from).norm()),
                               HandState{}, to - from);
        FUZZ_CHECK(st == (valid ? ReachMotionStatus::kOk : ReachMotionStatus::kInvalidInput),
                   "Start gave %s", ToString(st));
        if (st != ReachMotionStatus::kOk) {
          FUZZ_CHECK(Same(m, before), "a refused Start changed the motion");
          break;
        }
        HandState start;
        start.position = from;
        start.orientation = qf;
        CheckMotion(in, m, start);
        break;
      }
      case 2:
      case 3: {  // retarget in mid-motion
        const double t = m.start_time() + m.duration() * in.Any(-0.2, 1.2);
        const Eigen::Vector3d to = ReadPosition(in);
        const Eigen::Quaterniond qt = ReadOrientation(in);
        const bool with_law = in.Bool();
        const FittsLaw law = ReadLaw(in);
        const double duration = in.Any(0, 2);
        HandState old;
        static_cast<void>(m.Evaluate(t, &old));  // the state before, for the continuity check
        const ReachMotionStatus st =
            with_law ? m.Retarget(t, to, qt, law) : m.Retarget(t, to, qt, duration);
        FUZZ_TRACE("Retarget(%a, to (%a %a %a) q (%a %a %a %a), %s %a %a %a %a) = %s\n", t,
                   to.x(), to.y(), to.z(), qt.w(), qt.x(), qt.y(), qt.z(),
                   with_law ? "law" : "duration", with_law ? law.a : duration, law.b, law.width,
                   law.min_duration, ToString(st));
        const bool valid = std::isfinite(t) && IsFinite(to) && IsUnit(qt) &&
                           (with_law ? FittsOk(law, (to - old.position).norm())
                                     : std::isfinite(duration) && duration > 0) &&
                           IsRepresentableMotion(
                               t, DurationOf(with_law, law, duration, (to - old.position).norm()),
                               old, to - old.position);
        FUZZ_CHECK(st == (valid ? ReachMotionStatus::kOk : ReachMotionStatus::kInvalidInput),
                   "Retarget gave %s", ToString(st));
        if (st != ReachMotionStatus::kOk) {
          FUZZ_CHECK(Same(m, before), "a refused Retarget changed the motion");
          break;
        }
        HandState now;
        CheckState(m, t, now, m.Evaluate(t, &now));
        // Continuity: the new motion starts from the old one's state. A
        // retarget at or after the old end starts from rest on the old target.
        const double scale = Scale(old);
        FUZZ_CHECK((now.position - old.position).norm() <= 1e-12 * scale &&
                       (now.velocity - old.velocity).norm() <= 1e-9 * scale &&
                       (now.acceleration - old.acceleration).norm() <= 1e-9 * scale,
                   "retarget at %.17g jumps: position %.3g velocity %.3g acceleration %.3g", t,
                   (now.position - old.position).norm(), (now.velocity - old.velocity).norm(),
                   (now.acceleration - old.acceleration).norm());
        FUZZ_CHECK(AngleBetween(now.orientation, old.orientation) <= 1e-9 &&
                       (now.angular_velocity - old.angular_velocity).norm() <= 1e-9 * scale,
                   "retarget at %.17g turns: orientation %.3g angular velocity %.3g", t,
                   AngleBetween(now.orientation, old.orientation),
                   (now.angular_velocity - old.angular_velocity).norm());
        CheckMotion(in, m, now);
        break;
      }
      default: {  // evaluate anywhere, or a Fitts duration
        const double t = in.Any(m.start_time() - 1, m.end_time() + 1);
        CheckState(m, t, s, m.Evaluate(t, &s));
        const FittsLaw law = ReadLaw(in);
        const double d = in.Any(0, 3);
        double duration = -1;
        const ReachMotionStatus st = FittsDuration(law, d, &duration);
        FUZZ_TRACE("FittsDuration(a %a b %a width %a min %a, d %a) = %s %a\n", law.a, law.b,
                   law.width, law.min_duration, d, ToString(st), duration);
        const bool valid = FittsOk(law, d);
        FUZZ_CHECK(st == (valid ? ReachMotionStatus::kOk : ReachMotionStatus::kInvalidInput),
                   "FittsDuration gave %s", ToString(st));
        if (valid) {
          FUZZ_CHECK(std::isfinite(duration) && duration >= law.min_duration,
                     "Fitts duration %.17g (min %.17g)", duration, law.min_duration);
        } else {
          FUZZ_CHECK(duration == -1, "a refused FittsDuration wrote %.17g", duration);
        }
        break;
      }
    }
  }
  return 0;
}
