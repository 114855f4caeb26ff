// Body postures (paper "Body Control"): named joint values, each in a
// parameterization without singularities inside its range, so that linear
// interpolation between postures is meaningful. A posture may set only some
// joints (a mask): the paper's key postures leave out, e.g., the head.
//
// A PostureLayout (joint names, types, offsets into a flat value vector) is
// built once at setup time and shared, immutable, by every posture of a
// character. Postures are sized once; interpolation and blending write into a
// caller-owned output and allocate nothing.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace reach {

enum class JointType : uint8_t {
  kRootTranslation,  // 3 values: x, y, z, m
  kBall,             // 3 values: swing x, swing y (2D axis-angle, rad), then twist, rad
  kEuler2,           // 2 values: flexion, then twist, rad (a limb's mid joint, v3 v4)
  kHinge,            // 1 value: angle, rad
};
const char* ToString(JointType type);  // "root_translation", "ball", "euler2", "hinge"
int ValueCount(JointType type);        // 3, 3, 2, 1

enum class [[nodiscard]] PostureStatus : uint8_t {
  kOk,
  kInvalidInput,  // non-finite parameter or weights summing to zero
};
const char* ToString(PostureStatus status);  // "ok", "invalid_input"

struct JointSpec {
  std::string name;  // unique within a layout, not empty
  JointType type = JointType::kHinge;
};

class PostureLayout {
 public:
  // The layout of `joints`, in that order. Returns nullptr and sets *error
  // (when given) if a name is empty or repeated.
  static std::shared_ptr<const PostureLayout> Create(std::vector<JointSpec> joints,
                                                     std::string* error = nullptr);

  int joint_count() const { return static_cast<int>(joints_.size()); }
  int value_count() const { return value_count_; }  // total scalars of a full posture
  const std::string& name(int joint) const { return joints_[Check(joint)].name; }
  JointType type(int joint) const { return joints_[Check(joint)].type; }
  int offset(int joint) const { return offsets_[Check(joint)]; }  // first value index
  int size(int joint) const { return ValueCount(type(joint)); }
  // joint_count() + 1 entries: joint j holds values [offsets()[j], offsets()[j + 1]).
  std::span<const int> offsets() const { return offsets_; }

  // Index of the joint called `name`, or -1. Setup time (a linear scan); keep
  // the index for the tick path.
  int Find(std::string_view name) const;

 private:
  PostureLayout() = default;
  int Check(int joint) const;

  std::vector<JointSpec> joints_;
  std::vector<int> offsets_;
  int value_count_ = 0;
};

// Joint values of one posture plus a per-joint mask (set or not). Values of
// unset joints are kept at zero. Copy-assigning between postures of the same
// layout allocates nothing.
class Posture {
 public:
  Posture() = default;  // no layout: only useful as something to assign to
  // All joints unset. Allocates (setup time).
  explicit Posture(std::shared_ptr<const PostureLayout> layout);

  const std::shared_ptr<const PostureLayout>& layout() const { return layout_; }
  bool has_layout() const { return layout_ != nullptr; }
  bool SameLayout(const Posture& other) const { return layout_ == other.layout_; }
  int joint_count() const { return static_cast<int>(mask_.size()); }

  bool is_set(int joint) const;
  int set_count() const { return set_count_; }
  bool all_set() const { return set_count_ == joint_count(); }

  // Setters mark the joint set. Giving a joint of another type is a
  // programmer error (REACH_ASSERT).
  void SetTranslation(int joint, const Eigen::Vector3d& translation);
  void SetBall(int joint, const Eigen::Vector2d& swing, double twist);
  void SetEuler2(int joint, double flexion, double twist);
  void SetHinge(int joint, double angle);
  void SetValues(int joint, std::span<const double> values);  // size must match the type
  void Unset(int joint);  // values back to zero
  void UnsetAll();

  Eigen::Vector3d translation(int joint) const;
  Eigen::Vector2d swing(int joint) const;  // kBall
  double twist(int joint) const;           // kBall or kEuler2
  double flexion(int joint) const;         // kEuler2
  double hinge(int joint) const;
  std::span<const double> values(int joint) const;

  // Flat values in layout order (unset joints hold zeros).
  const Eigen::VectorXd& values() const { return values_; }
  const std::vector<uint8_t>& mask() const { return mask_; }

  // True when every set value is finite.
  bool AllFinite() const;
  // Every set value has |v| <= bound (NaN never is).
  bool AllWithin(double bound) const;

 private:
  friend PostureStatus Lerp(const Posture& a, const Posture& b, double t, Posture* out);
  friend PostureStatus Blend3(const Posture& a, const Posture& b, const Posture& c,
                              const Eigen::Vector3d& weights, Posture* out);
  int CheckType(int joint, JointType type) const;
  void MarkSet(int joint);

  std::shared_ptr<const PostureLayout> layout_;
  Eigen::VectorXd values_;
  std::vector<uint8_t> mask_;  // 1 = set
  int set_count_ = 0;
};

// Interpolation between a and b, t clamped to [0, 1], written into *out (which
// must share the layout and may alias a or b). Per joint:
//   set in a and b  -> (1 - t) a + t b  (exactly a at t = 0, b at t = 1)
//   set only in a   -> a's value;  set only in b -> b's value;  neither -> unset.
// So interp(p_init, p_B, u) with a p_init that sets every joint leaves the
// joints p_B does not control at p_init for every u. Values are plain numbers
// (no angle wrapping): the parameterization has no singularity in the joint
// ranges (paper "Body Control"). Non-finite t: *out = a, kInvalidInput.
PostureStatus Lerp(const Posture& a, const Posture& b, double t, Posture* out);

// Barycentric blend of three postures (paper "Body Control"), weights for a,
// b, c. Negative weights (rounding outside a triangle) count as 0. Per joint
// the weights are renormalized over the keys that set it with a weight > 0;
// a joint set by none of those is unset. Thus at a key's own vertex (weight
// 1, 0, 0) the result is exactly that key, mask included, and both sides of
// an edge agree on it. *out must share the layout and may alias an input.
// Non-finite weights or no positive weight: *out = a, kInvalidInput.
PostureStatus Blend3(const Posture& a, const Posture& b, const Posture& c,
                     const Eigen::Vector3d& weights, Posture* out);

}  // namespace reach
