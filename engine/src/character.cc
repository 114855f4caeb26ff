#include "reach/engine/character.h"

#include <cmath>
#include <stdexcept>

#include "reach/ik/assert.h"
#include "reach/ik/math.h"
#include "reach/ik/swing_twist.h"

namespace reach {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector2d;
using Eigen::Vector3d;

[[noreturn]] void Fail(const std::string& message) {
  throw std::invalid_argument("character: " + message);
}

int RequireJoint(const Skeleton& skeleton, const std::string& name, const char* limb,
                 const char* role) {
  const int j = skeleton.Find(name);
  if (j < 0) Fail(std::string(limb) + " " + role + ": no joint named '" + name + "'");
  return j;
}

bool ValidEllipse(const SwingEllipse& e) {
  return IsFinite(e.rx) && IsFinite(e.ry) && e.rx > 0 && e.ry > 0;
}
bool ValidRange(const Range& r) { return IsFinite(r.min) && IsFinite(r.max) && r.min <= r.max; }

Quaterniond FlexionQuat(double angle) { return Quaterniond(Eigen::AngleAxisd(angle, Vector3d::UnitY())); }

// Rotation of the rest chain strictly between `from` (exclusive) and `to`
// (exclusive), i.e. model(parent(to)) = model(from) * result at rest.
Quaterniond RestChainRotation(const Skeleton& skeleton, int from, int to) {
  Quaterniond r = Quaterniond::Identity();
  for (int j = skeleton.parent(to); j != from; j = skeleton.parent(j))
    r = skeleton.rest_local(j).rotation * r;
  return r;
}

// The canonical rest frame K of a non-limb joint (see character.h).
Matrix3d RestFrame(const Skeleton& skeleton, int joint, const Matrix3d& body) {
  const Vector3d up = body.col(1), forward = body.col(2);
  const Vector3d pos = skeleton.rest_model(joint).translation;
  Vector3d reference = up;
  const int parent = skeleton.parent(joint);
  if (parent >= 0) {
    const Vector3d from_parent = pos - skeleton.rest_model(parent).translation;
    if (from_parent.norm() > 1e-9) reference = from_parent.normalized();
  }
  Vector3d dir = reference;
  double best = -2;
  for (int c = joint + 1; c < skeleton.joint_count(); ++c) {
    if (skeleton.parent(c) != joint) continue;
    const Vector3d to_child = skeleton.rest_model(c).translation - pos;
    if (to_child.norm() <= 1e-9) continue;
    const double score = to_child.normalized().dot(reference);
    if (score > best) {
      best = score;
      dir = to_child.normalized();
    }
  }
  Vector3d x0 = forward;
  if (std::abs(forward.dot(dir)) > std::cos(Deg(25))) x0 = -up;
  const Vector3d x = (x0 - x0.dot(dir) * dir).normalized();
  Matrix3d k;
  k.col(0) = x;
  k.col(1) = dir.cross(x);
  k.col(2) = dir;
  return k;
}

}  // namespace

Character::Character(std::shared_ptr<const Skeleton> skeleton, const CharacterDef& def)
    : skeleton_(std::move(skeleton)) {
  if (!skeleton_) Fail("no skeleton");
  const Skeleton& sk = *skeleton_;

  // Body frame: x = left = up x forward, y = up, z = forward.
  const Vector3d up = def.up, forward = def.forward;
  if (!IsFinite(up) || !IsFinite(forward) || std::abs(up.norm() - 1) > 1e-9 ||
      std::abs(forward.norm() - 1) > 1e-9 || std::abs(up.dot(forward)) > 1e-9)
    Fail("up and forward must be orthogonal unit vectors");
  body_axes_.col(0) = up.cross(forward);
  body_axes_.col(1) = up;
  body_axes_.col(2) = forward;

  frames_.assign(sk.joint_count(), JointFrame{});
  for (int j = 0; j < sk.joint_count(); ++j) {
    // Non-limb joints: local = rest * O * Q * O^-1 with O = K in the joint's rest frame.
    const Quaterniond k(RestFrame(sk, j, body_axes_));
    const Quaterniond o = (sk.rest_model(j).rotation.conjugate() * k).normalized();
    frames_[j].pre = (sk.rest_local(j).rotation * o).normalized();
    frames_[j].post = o.conjugate();
  }

  for (int k = 0; k < 4; ++k) {
    const LimbKind kind = static_cast<LimbKind>(k);
    const LimbDef& ld = def.limbs[k];
    const char* label = ToString(kind);
    LimbAdapter& a = limbs_[k];
    a.kind = kind;
    a.base = RequireJoint(sk, ld.base, label, "base");
    a.mid = RequireJoint(sk, ld.mid, label, "mid");
    a.end = RequireJoint(sk, ld.end, label, "end");
    if (a.mid == a.base || a.end == a.mid || !sk.IsAncestor(a.base, a.mid) ||
        !sk.IsAncestor(a.mid, a.end))
      Fail(std::string(label) + ": '" + ld.end + "' must be below '" + ld.mid +
           "', which must be below '" + ld.base + "'");
    a.frame_parent = sk.parent(a.base);
    if (a.frame_parent < 0)
      Fail(std::string(label) + ": base '" + ld.base + "' needs a parent (clavicle, pelvis)");
    for (int other = 0; other < k; ++other) {
      const LimbAdapter& b = limbs_[other];
      for (int j : {a.base, a.mid, a.end})
        if (j == b.base || j == b.mid || j == b.end)
          Fail(std::string(label) + ": joint '" + sk.name(j) + "' already belongs to " +
               ToString(b.kind));
    }
    a.chain.clear();
    for (int j = a.end; j != a.base; j = sk.parent(j)) a.chain.insert(a.chain.begin(), j);
    a.chain.insert(a.chain.begin(), a.base);
    a.subtree.clear();
    for (int j = a.base; j < sk.joint_count(); ++j)
      if (sk.IsAncestor(a.base, j)) a.subtree.push_back(j);

    // The canonical base frame: body-aligned axes, at the base joint, fixed to its parent.
    const Transform& parent_rest = sk.rest_model(a.frame_parent);
    const Quaterniond axes_ms(Matrix3d(body_axes_ * CanonicalAxes(kind)));
    a.parent_from_frame.translation = sk.rest_local(a.base).translation;
    a.parent_from_frame.rotation = (parent_rest.rotation.conjugate() * axes_ms).normalized();
    const Transform frame_rest = parent_rest * a.parent_from_frame;

    const Vector3d base_pos = sk.rest_model(a.base).translation;
    const Vector3d mid_pos = sk.rest_model(a.mid).translation;
    const Vector3d end_pos = sk.rest_model(a.end).translation;
    const Vector3d upper_fs = frame_rest.rotation.conjugate() * (mid_pos - base_pos);
    const Vector3d lower_fs = frame_rest.rotation.conjugate() * (end_pos - mid_pos);
    const double upper = upper_fs.norm(), lower = lower_fs.norm();
    if (!(upper > 1e-6) || !(lower > 1e-6))
      Fail(std::string(label) + ": zero-length bone between '" + ld.base + "', '" + ld.mid +
           "' and '" + ld.end + "'");
    const Vector3d d1 = upper_fs / upper, d2 = lower_fs / lower;
    // Folded back at rest: the swing from +z (or from the upper bone) would be
    // near its singularity and the canonical frames ill-defined.
    if (d1.z() < -0.98)
      Fail(std::string(label) + ": the rest pose points the limb against its canonical direction");
    if (d1.dot(d2) < -0.98) Fail(std::string(label) + ": the rest pose folds the limb back");
    const Quaterniond base_rest = Quaterniond::FromTwoVectors(Vector3d::UnitZ(), d1);
    const Quaterniond mid_rest = Quaterniond::FromTwoVectors(d1, d2) * base_rest;
    const Quaterniond end_rest = mid_rest;
    a.base_to_rig = ((frame_rest.rotation * base_rest).conjugate() * sk.rest_model(a.base).rotation).normalized();
    a.mid_to_rig = ((frame_rest.rotation * mid_rest).conjugate() * sk.rest_model(a.mid).rotation).normalized();
    a.end_to_rig = ((frame_rest.rotation * end_rest).conjugate() * sk.rest_model(a.end).rotation).normalized();

    if (!IsFinite(ld.end_offset)) Fail(std::string(label) + ": end offset is not finite");
    a.limb = MakeLimb(kind, upper, lower);
    a.limb.end_offset = a.end_to_rig * ld.end_offset;
    if (ld.limits) {
      const LimbLimits& l = *ld.limits;
      if (!ValidEllipse(l.base_swing) || !ValidEllipse(l.end_swing) || !ValidRange(l.base_twist) ||
          !ValidRange(l.mid_flexion) || !ValidRange(l.mid_twist))
        Fail(std::string(label) + ": malformed limits");
      a.limb.limits = l;
    }

    // Limb joints: local = pre * Q * post (character.h).
    frames_[a.base].pre = a.parent_from_frame.rotation;
    frames_[a.base].post = a.base_to_rig;
    frames_[a.mid].pre = (RestChainRotation(sk, a.base, a.mid).conjugate() * a.base_to_rig.conjugate()).normalized();
    frames_[a.mid].post = a.mid_to_rig;
    frames_[a.end].pre = (RestChainRotation(sk, a.mid, a.end).conjugate() * a.mid_to_rig.conjugate()).normalized();
    frames_[a.end].post = a.end_to_rig;
  }
}

const LimbAdapter* Character::LimbOf(int joint, int* role) const {
  for (const LimbAdapter& a : limbs_) {
    const int r = joint == a.base ? 0 : joint == a.mid ? 1 : joint == a.end ? 2 : -1;
    if (r < 0) continue;
    if (role != nullptr) *role = r;
    return &a;
  }
  return nullptr;
}

Transform LimbBaseFrame(const LimbAdapter& limb, const Pose& pose) {
  return pose.model[limb.frame_parent] * limb.parent_from_frame;
}

LimbGoal LimbGoalInFrame(const Transform& base_ms, const Vector3d& p_ms, const Quaterniond& q_ms,
                         bool has_orientation, bool for_effector) {
  LimbGoal goal;
  const Quaterniond inv = base_ms.rotation.conjugate();
  goal.position = inv * (p_ms - base_ms.translation);
  goal.orientation = (inv * q_ms).normalized();
  goal.has_orientation = has_orientation;
  goal.for_effector = for_effector;
  return goal;
}

namespace {

// Local rotation of chain joint j for `config` (intermediate joints: rest).
Transform ChainLocal(const Character& character, const LimbAdapter& limb, const Quaterniond& q_base,
                     const Quaterniond& q_mid, const Quaterniond& q_end, int j) {
  const Skeleton& sk = character.skeleton();
  Transform local = sk.rest_local(j);
  const JointFrame& f = character.frame(j);
  if (j == limb.base) {
    local.rotation = f.pre * q_base * f.post;
  } else if (j == limb.mid) {
    local.rotation = f.pre * q_mid * f.post;
  } else if (j == limb.end) {
    local.rotation = f.pre * q_end * f.post;
  }
  return local;
}

struct ConfigQuats {
  Quaterniond base, mid, end;
  explicit ConfigQuats(const LimbConfig& c)
      : base(SwingQuat(Vector2d(c[0], c[1])) * TwistQuat(c[2])),
        mid(FlexionQuat(c[3]) * TwistQuat(c[4])),
        end(SwingQuat(Vector2d(c[5], c[6]))) {}
};

}  // namespace

void ApplyLimbConfig(const Character& character, const LimbAdapter& limb,
                     const LimbConfig& config, Pose* pose) {
  const Skeleton& sk = character.skeleton();
  const ConfigQuats q(config);
  for (int j : limb.chain) pose->local[j] = ChainLocal(character, limb, q.base, q.mid, q.end, j);
  for (int j : limb.subtree) pose->model[j] = pose->model[sk.parent(j)] * pose->local[j];
}

void LimbChainModel(const Character& character, const LimbAdapter& limb, const LimbConfig& config,
                    const Pose& pose, std::span<Transform> out) {
  LimbChainModel(character, limb, config, pose.model[limb.frame_parent], out);
}

void LimbChainModel(const Character& character, const LimbAdapter& limb, const LimbConfig& config,
                    const Transform& frame_parent_ms, std::span<Transform> out) {
  REACH_ASSERT(out.size() == limb.chain.size(), "LimbChainModel: one transform per chain joint");
  const ConfigQuats q(config);
  Transform parent = frame_parent_ms;
  for (size_t k = 0; k < limb.chain.size(); ++k) {
    const int j = limb.chain[k];
    // Chain joints are parents of each other, base first.
    out[k] = parent * ChainLocal(character, limb, q.base, q.mid, q.end, j);
    parent = out[k];
  }
}

LimbConfig ReadLimbConfig(const Character& character, const LimbAdapter& limb, const Pose& pose) {
  auto canonical = [&](int j) {
    const JointFrame& f = character.frame(j);
    return Quaterniond(f.pre.conjugate() * pose.local[j].rotation * f.post.conjugate());
  };
  const SwingTwist base = DecomposeSwingTwist(canonical(limb.base)).value;
  const SwingTwist mid = DecomposeSwingTwist(canonical(limb.mid)).value;
  const SwingTwist end = DecomposeSwingTwist(canonical(limb.end)).value;
  LimbConfig c;
  // The mid swing's x part is not in the 7-DOF model: its y part is v3.
  c << base.swing.x(), base.swing.y(), base.twist, mid.swing.y(), mid.twist, end.swing.x(),
      end.swing.y();
  return c;
}

LimbEnd ReadLimbEnd(const LimbAdapter& limb, const Pose& pose) {
  LimbEnd e;
  e.mid = pose.model[limb.mid].translation;
  e.end = pose.model[limb.end].translation;
  e.orientation = pose.model[limb.end].rotation * limb.end_to_rig.conjugate();
  e.effector = e.end + e.orientation * limb.limb.end_offset;
  return e;
}

PostureBinding::PostureBinding(std::shared_ptr<const Character> character,
                               std::shared_ptr<const PostureLayout> layout)
    : character_(std::move(character)), layout_(std::move(layout)) {
  if (!character_ || !layout_) throw std::invalid_argument("posture binding: no character or layout");
  const Skeleton& sk = character_->skeleton();
  joints_.resize(layout_->joint_count());
  translation_axes_.resize(layout_->joint_count());
  for (int i = 0; i < layout_->joint_count(); ++i) {
    const std::string& name = layout_->name(i);
    int j = sk.Find(name);
    constexpr std::string_view kSuffix = ".translation";
    if (j < 0 && layout_->type(i) == JointType::kRootTranslation && name.size() > kSuffix.size() &&
        name.ends_with(kSuffix))
      j = sk.Find(std::string_view(name).substr(0, name.size() - kSuffix.size()));
    if (j < 0)
      throw std::invalid_argument("posture binding: layout joint '" + name +
                                  "' is not a joint of the skeleton");
    joints_[i] = j;
    // Body-frame displacement -> the joint's parent space, at rest.
    const int p = sk.parent(j);
    const Matrix3d to_parent =
        p < 0 ? Matrix3d::Identity() : sk.rest_model(p).rotation.conjugate().toRotationMatrix();
    translation_axes_[i] = to_parent * character_->body_axes();
  }
}

void PostureBinding::Apply(const Posture& posture, Pose* pose) const {
  REACH_ASSERT(posture.layout() == layout_, "posture of another layout");
  const Skeleton& sk = character_->skeleton();
  for (int i = 0; i < layout_->joint_count(); ++i) {
    if (!posture.is_set(i)) continue;
    const int j = joints_[i];
    const JointFrame& f = character_->frame(j);
    Transform& local = pose->local[j];
    switch (layout_->type(i)) {
      case JointType::kRootTranslation:
        local.translation =
            sk.rest_local(j).translation + translation_axes_[i] * posture.translation(i);
        break;
      case JointType::kBall:
        local.rotation = f.pre * SwingQuat(posture.swing(i)) * TwistQuat(posture.twist(i)) * f.post;
        break;
      case JointType::kEuler2:
        local.rotation = f.pre * FlexionQuat(posture.flexion(i)) * TwistQuat(posture.twist(i)) * f.post;
        break;
      case JointType::kHinge:
        local.rotation = f.pre * FlexionQuat(posture.hinge(i)) * f.post;
        break;
    }
  }
}

void PostureBinding::Read(const Pose& pose, Posture* posture) const {
  REACH_ASSERT(posture->layout() == layout_, "posture of another layout");
  const Skeleton& sk = character_->skeleton();
  for (int i = 0; i < layout_->joint_count(); ++i) {
    const int j = joints_[i];
    const JointFrame& f = character_->frame(j);
    const Transform& local = pose.local[j];
    const Quaterniond q = f.pre.conjugate() * local.rotation * f.post.conjugate();
    switch (layout_->type(i)) {
      case JointType::kRootTranslation:
        posture->SetTranslation(i, translation_axes_[i].transpose() *
                                       (local.translation - sk.rest_local(j).translation));
        break;
      case JointType::kBall: {
        const SwingTwist st = DecomposeSwingTwist(q).value;
        posture->SetBall(i, st.swing, st.twist);
        break;
      }
      case JointType::kEuler2: {
        const SwingTwist st = DecomposeSwingTwist(q).value;
        posture->SetEuler2(i, st.swing.y(), st.twist);
        break;
      }
      case JointType::kHinge: {
        // The rotation's part about y (exact for a pure hinge rotation).
        const Quaterniond qn = q.w() < 0 ? Quaterniond(-q.w(), -q.x(), -q.y(), -q.z()) : q;
        posture->SetHinge(i, 2 * std::atan2(qn.y(), qn.w()));
        break;
      }
    }
  }
}

}  // namespace reach
