#include "reach/ik/posture.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "reach/ik/assert.h"

namespace reach {

const char* ToString(JointType type) {
  switch (type) {
    case JointType::kRootTranslation: return "root_translation";
    case JointType::kBall: return "ball";
    case JointType::kEuler2: return "euler2";
    case JointType::kHinge: return "hinge";
  }
  return "unknown";
}

int ValueCount(JointType type) {
  switch (type) {
    case JointType::kRootTranslation: return 3;
    case JointType::kBall: return 3;
    case JointType::kEuler2: return 2;
    case JointType::kHinge: return 1;
  }
  return 0;
}

const char* ToString(PostureStatus status) {
  switch (status) {
    case PostureStatus::kOk: return "ok";
    case PostureStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

// ---------------------------------------------------------------- layout

std::shared_ptr<const PostureLayout> PostureLayout::Create(std::vector<JointSpec> joints,
                                                           std::string* error) {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name.empty()) {
      if (error) *error = "joint " + std::to_string(i) + " has an empty name";
      return nullptr;
    }
    if (ValueCount(joints[i].type) == 0) {
      if (error) *error = "joint '" + joints[i].name + "' has an unknown type";
      return nullptr;
    }
    for (size_t k = 0; k < i; ++k) {
      if (joints[k].name == joints[i].name) {
        if (error) *error = "joint name '" + joints[i].name + "' is repeated";
        return nullptr;
      }
    }
  }
  // Not make_shared: the constructor is private.
  std::shared_ptr<PostureLayout> layout(new PostureLayout());
  layout->offsets_.reserve(joints.size() + 1);
  int offset = 0;
  for (const JointSpec& joint : joints) {
    layout->offsets_.push_back(offset);
    offset += ValueCount(joint.type);
  }
  layout->offsets_.push_back(offset);
  layout->value_count_ = offset;
  layout->joints_ = std::move(joints);
  return layout;
}

int PostureLayout::Find(std::string_view name) const {
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int PostureLayout::Check(int joint) const {
  REACH_ASSERT(joint >= 0 && joint < joint_count(), "joint index out of range");
  return joint;
}

// ---------------------------------------------------------------- posture

Posture::Posture(std::shared_ptr<const PostureLayout> layout) : layout_(std::move(layout)) {
  REACH_ASSERT(layout_ != nullptr, "a posture needs a layout");
  values_ = Eigen::VectorXd::Zero(layout_->value_count());
  mask_.assign(static_cast<size_t>(layout_->joint_count()), 0);
}

bool Posture::is_set(int joint) const {
  REACH_ASSERT(joint >= 0 && joint < joint_count(), "joint index out of range");
  return mask_[static_cast<size_t>(joint)] != 0;
}

int Posture::CheckType(int joint, JointType type) const {
  REACH_ASSERT(layout_ != nullptr, "posture has no layout");
  REACH_ASSERT(layout_->type(joint) == type, "joint has another type");
  return layout_->offset(joint);
}

void Posture::MarkSet(int joint) {
  uint8_t& m = mask_[static_cast<size_t>(joint)];
  if (m == 0) {
    m = 1;
    ++set_count_;
  }
}

void Posture::SetTranslation(int joint, const Eigen::Vector3d& translation) {
  const int o = CheckType(joint, JointType::kRootTranslation);
  values_.segment<3>(o) = translation;
  MarkSet(joint);
}

void Posture::SetBall(int joint, const Eigen::Vector2d& swing, double twist) {
  const int o = CheckType(joint, JointType::kBall);
  values_.segment<2>(o) = swing;
  values_[o + 2] = twist;
  MarkSet(joint);
}

void Posture::SetEuler2(int joint, double flexion, double twist) {
  const int o = CheckType(joint, JointType::kEuler2);
  values_[o] = flexion;
  values_[o + 1] = twist;
  MarkSet(joint);
}

void Posture::SetHinge(int joint, double angle) {
  const int o = CheckType(joint, JointType::kHinge);
  values_[o] = angle;
  MarkSet(joint);
}

void Posture::SetValues(int joint, std::span<const double> values) {
  REACH_ASSERT(layout_ != nullptr, "posture has no layout");
  REACH_ASSERT(static_cast<int>(values.size()) == layout_->size(joint),
               "value count does not match the joint type");
  const int o = layout_->offset(joint);
  for (size_t i = 0; i < values.size(); ++i) values_[o + static_cast<int>(i)] = values[i];
  MarkSet(joint);
}

void Posture::Unset(int joint) {
  REACH_ASSERT(layout_ != nullptr, "posture has no layout");
  const int o = layout_->offset(joint);
  values_.segment(o, layout_->size(joint)).setZero();
  uint8_t& m = mask_[static_cast<size_t>(joint)];
  if (m != 0) {
    m = 0;
    --set_count_;
  }
}

void Posture::UnsetAll() {
  values_.setZero();
  std::fill(mask_.begin(), mask_.end(), uint8_t{0});
  set_count_ = 0;
}

Eigen::Vector3d Posture::translation(int joint) const {
  return values_.segment<3>(CheckType(joint, JointType::kRootTranslation));
}

Eigen::Vector2d Posture::swing(int joint) const {
  return values_.segment<2>(CheckType(joint, JointType::kBall));
}

double Posture::twist(int joint) const {
  REACH_ASSERT(layout_ != nullptr, "posture has no layout");
  const JointType type = layout_->type(joint);
  REACH_ASSERT(type == JointType::kBall || type == JointType::kEuler2, "joint has no twist");
  return values_[layout_->offset(joint) + (type == JointType::kBall ? 2 : 1)];
}

double Posture::flexion(int joint) const {
  return values_[CheckType(joint, JointType::kEuler2)];
}

double Posture::hinge(int joint) const { return values_[CheckType(joint, JointType::kHinge)]; }

std::span<const double> Posture::values(int joint) const {
  REACH_ASSERT(layout_ != nullptr, "posture has no layout");
  return {values_.data() + layout_->offset(joint), static_cast<size_t>(layout_->size(joint))};
}

bool Posture::AllFinite() const {
  if (!layout_) return true;
  const std::span<const int> offsets = layout_->offsets();
  for (int j = 0; j < joint_count(); ++j) {
    if (mask_[static_cast<size_t>(j)] == 0) continue;
    for (int i = offsets[j]; i < offsets[j + 1]; ++i) {
      if (!std::isfinite(values_[i])) return false;
    }
  }
  return true;
}

bool Posture::AllWithin(double bound) const {
  if (!layout_) return true;
  const std::span<const int> offsets = layout_->offsets();
  for (int j = 0; j < joint_count(); ++j) {
    if (mask_[static_cast<size_t>(j)] == 0) continue;
    for (int i = offsets[j]; i < offsets[j + 1]; ++i) {
      if (!(std::abs(values_[i]) <= bound)) return false;
    }
  }
  return true;
}

// ---------------------------------------------------------------- blending

PostureStatus Lerp(const Posture& a, const Posture& b, double t, Posture* out) {
  REACH_ASSERT(out != nullptr, "Lerp needs an output");
  REACH_ASSERT(a.has_layout() && a.SameLayout(b) && a.SameLayout(*out),
               "Lerp needs postures of one layout");
  if (!std::isfinite(t)) {
    *out = a;
    return PostureStatus::kInvalidInput;
  }
  t = std::clamp(t, 0.0, 1.0);
  if (a.all_set() && b.all_set()) {
    // (1 - t) a + t b rather than a + t (b - a): exact at both ends.
    out->values_ = (1.0 - t) * a.values_ + t * b.values_;
    std::fill(out->mask_.begin(), out->mask_.end(), uint8_t{1});
    out->set_count_ = out->joint_count();
    return PostureStatus::kOk;
  }
  const std::span<const int> offsets = a.layout_->offsets();
  int set_count = 0;
  for (int j = 0; j < a.joint_count(); ++j) {
    const size_t js = static_cast<size_t>(j);
    const bool in_a = a.mask_[js] != 0, in_b = b.mask_[js] != 0;
    for (int i = offsets[j]; i < offsets[j + 1]; ++i) {
      const double va = a.values_[i], vb = b.values_[i];
      out->values_[i] = in_a && in_b ? (1.0 - t) * va + t * vb : in_a ? va : in_b ? vb : 0.0;
    }
    out->mask_[js] = in_a || in_b ? 1 : 0;
    set_count += out->mask_[js];
  }
  out->set_count_ = set_count;
  return PostureStatus::kOk;
}

PostureStatus Blend3(const Posture& a, const Posture& b, const Posture& c,
                     const Eigen::Vector3d& weights, Posture* out) {
  REACH_ASSERT(out != nullptr, "Blend3 needs an output");
  REACH_ASSERT(a.has_layout() && a.SameLayout(b) && a.SameLayout(c) && a.SameLayout(*out),
               "Blend3 needs postures of one layout");
  if (!weights.allFinite()) {
    *out = a;
    return PostureStatus::kInvalidInput;
  }
  const double w[3] = {std::max(weights[0], 0.0), std::max(weights[1], 0.0),
                       std::max(weights[2], 0.0)};
  if (w[0] + w[1] + w[2] <= 0.0) {
    *out = a;
    return PostureStatus::kInvalidInput;
  }
  // Written as x_m + sum_k w_k (x_k - x_m) around the heaviest key m rather
  // than sum_k w_k x_k: exact at a vertex and where the keys agree (a joint
  // no key varies stays bit-identical).
  const Posture* keys[3] = {&a, &b, &c};
  if (a.all_set() && b.all_set() && c.all_set()) {
    const double total = w[0] + w[1] + w[2];
    const int m = w[0] >= w[1] ? (w[0] >= w[2] ? 0 : 2) : (w[1] >= w[2] ? 1 : 2);
    const int o1 = m == 0 ? 1 : 0, o2 = m == 2 ? 1 : 2;
    const double w1 = w[o1] / total, w2 = w[o2] / total;
    const Eigen::VectorXd& xm = keys[m]->values_;
    out->values_ = xm + w1 * (keys[o1]->values_ - xm) + w2 * (keys[o2]->values_ - xm);
    std::fill(out->mask_.begin(), out->mask_.end(), uint8_t{1});
    out->set_count_ = out->joint_count();
    return PostureStatus::kOk;
  }
  const std::span<const int> offsets = a.layout_->offsets();
  int set_count = 0;
  for (int j = 0; j < a.joint_count(); ++j) {
    const size_t js = static_cast<size_t>(j);
    double wj[3];
    double total = 0;
    int m = -1;
    for (int k = 0; k < 3; ++k) {
      wj[k] = keys[k]->mask_[js] != 0 ? w[k] : 0.0;
      total += wj[k];
      if (wj[k] > 0.0 && (m < 0 || wj[k] > wj[m])) m = k;
    }
    if (m < 0) {
      for (int i = offsets[j]; i < offsets[j + 1]; ++i) out->values_[i] = 0.0;
      out->mask_[js] = 0;
      continue;
    }
    for (int k = 0; k < 3; ++k) wj[k] /= total;
    for (int i = offsets[j]; i < offsets[j + 1]; ++i) {
      const double xm = keys[m]->values_[i];
      double v = xm;
      // Keys that do not set the joint (weight 0) are skipped, not multiplied.
      for (int k = 0; k < 3; ++k) {
        if (k != m && wj[k] > 0.0) v += wj[k] * (keys[k]->values_[i] - xm);
      }
      out->values_[i] = v;
    }
    out->mask_[js] = 1;
    ++set_count;
  }
  out->set_count_ = set_count;
  return PostureStatus::kOk;
}

}  // namespace reach
