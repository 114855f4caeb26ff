// A body behavior as plain data (the XML file's content, typed): key postures
// attached to shoulder swings (paper eq. 8), optional per-key swivel-search
// parameters (paper "Extended Behaviors") and the weight function of the
// overall method. Values are kept in the unit the file was written in, so a
// behavior loaded and saved again is the same data; BuildBehavior (scene.h)
// turns it into an ik BodyBehavior for one character. docs/scene_format.md
// describes the format.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reach/ik/limb.h"
#include "reach/ik/posture.h"
#include "reach/ik/weight.h"
#include "reach/scene/load_error.h"

namespace reach {

enum class AngleUnit : uint8_t { kDegrees, kRadians };
const char* ToString(AngleUnit unit);  // "degrees", "radians"

// Angle in `unit` to radians.
double ToRadians(double angle, AngleUnit unit);

// One joint's values in a posture, in layout order of its type (posture.h):
// root_translation x y z (m, body frame: x left, y up, z forward); ball
// swing x, swing y, twist; euler2 flexion, twist; hinge angle.
struct JointValuesDesc {
  std::string joint;            // a layout joint
  std::vector<double> values;   // angles in the behavior's unit
  SourceLocation where;
  friend bool operator==(const JointValuesDesc&, const JointValuesDesc&) = default;
};

struct LayoutJointDesc {
  // A skeleton joint, or a role (limb_guess.h: "pelvis", "spine_01",
  // "clavicle_r", "upperarm_l", ...) that the character maps to one; with
  // ".translation" appended for a root_translation joint.
  std::string name;
  JointType type = JointType::kBall;
  SourceLocation where;
  friend bool operator==(const LayoutJointDesc&, const LayoutJointDesc&) = default;
};

// Swivel-search parameters of a key (initial, min, max), in the behavior's unit.
struct SwivelDesc {
  double initial = 30, min = -15, max = 130;
  SourceLocation where;
  friend bool operator==(const SwivelDesc&, const SwivelDesc&) = default;
};

struct BehaviorKeyDesc {
  Eigen::Vector2d swing = Eigen::Vector2d::Zero();  // shoulder swing (sx, sy), behavior's unit
  std::vector<JointValuesDesc> joints;               // the joints this key sets (a mask)
  std::optional<SwivelDesc> swivel;
  SourceLocation where;
  friend bool operator==(const BehaviorKeyDesc&, const BehaviorKeyDesc&) = default;
};

// A posture for one of the triangulation's four frame keys (0..3:
// (-hx,-hy), (+hx,-hy), (+hx,+hy), (-hx,+hy)); frame keys not listed keep the
// neutral posture.
struct FrameKeyDesc {
  int corner = 0;
  std::vector<JointValuesDesc> joints;
  std::optional<SwivelDesc> swivel;
  SourceLocation where;
  friend bool operator==(const FrameKeyDesc&, const FrameKeyDesc&) = default;
};

// f_weight of the overall method. kCustom cannot be written in a file.
struct WeightDesc {
  WeightKind kind = WeightKind::kQuadratic;
  std::optional<double> arm_length;  // m, > 0; none: the character's arm in full extension
  double k = 0.8;                    // quadratic: f(a) = k, in (0, 1]
  double constant = 1.0;             // constant: u, in [0, 1]
  SourceLocation where;
  friend bool operator==(const WeightDesc&, const WeightDesc&) = default;
};

// The behavior's default swivel search; fields not given take the arm's
// DefaultSearch (ik/swivel_search.h). Angles in the behavior's unit.
struct SearchDesc {
  std::optional<double> initial, min, max, step, growth;
  std::optional<int> max_tests;
  std::optional<bool> use_limit_intervals;
  SourceLocation where;
  friend bool operator==(const SearchDesc&, const SearchDesc&) = default;
};

struct BehaviorDesc {
  std::string name;
  LimbKind arm = LimbKind::kRightArm;  // the arm whose shoulder swing it is indexed by
  AngleUnit angles = AngleUnit::kDegrees;
  // The valid swing ellipse (rx, ry) of eq. 7; none: the character's
  // shoulder limits. Behavior's unit.
  std::optional<Eigen::Vector2d> range;
  std::optional<double> frame_margin;  // behavior's unit; none: 20 degrees
  WeightDesc weight;
  SearchDesc search;
  std::vector<LayoutJointDesc> layout;  // the joints the behavior controls
  std::vector<JointValuesDesc> neutral;  // layout joints not listed are 0
  std::vector<FrameKeyDesc> frame_keys;
  std::vector<BehaviorKeyDesc> keys;
  SourceLocation where;
  friend bool operator==(const BehaviorDesc&, const BehaviorDesc&) = default;
};

// The behavior for the other arm: swings (sx, sy) -> (-sx, sy); ball values
// (sx, sy, twist) -> (-sx, sy, -twist); euler2 (flexion, twist) ->
// (flexion, -twist); translations x -> -x; the sides of joint names swap
// (limb_guess.h: MirrorJointName).
BehaviorDesc MirrorBehavior(const BehaviorDesc& behavior);

}  // namespace reach
