#include "reach/ik/behavior.h"

#include <algorithm>
#include <cmath>

#include "reach/ik/assert.h"

namespace reach {
namespace {

BehaviorEditStatus FromTriangulation(TriangulationStatus status) {
  switch (status) {
    case TriangulationStatus::kOk: return BehaviorEditStatus::kOk;
    case TriangulationStatus::kDuplicate: return BehaviorEditStatus::kDuplicate;
    case TriangulationStatus::kOutsideFrame: return BehaviorEditStatus::kOutsideFrame;
    case TriangulationStatus::kInvalidInput: return BehaviorEditStatus::kInvalidInput;
    case TriangulationStatus::kUnknownVertex: return BehaviorEditStatus::kUnknownKey;
    case TriangulationStatus::kFrameVertex: return BehaviorEditStatus::kFrameKey;
  }
  return BehaviorEditStatus::kInvalidInput;
}

bool ValidSwivel(const SwivelParams& p) {
  return std::abs(p.initial) <= kMaxSwivelParam && std::abs(p.min) <= kMaxSwivelParam &&
         std::abs(p.max) <= kMaxSwivelParam && p.min <= p.initial && p.initial <= p.max;
}

}  // namespace

Eigen::Vector2d BodyBehavior::FrameHalves(const SwingEllipse& e, double margin) {
  REACH_ASSERT(std::isfinite(e.rx) && e.rx > 0 && std::isfinite(e.ry) && e.ry > 0,
               "swing ellipse semi-axes must be > 0");
  REACH_ASSERT(std::isfinite(margin) && margin > 0, "frame margin must be > 0");
  const double c = kMaxFrameCorner;
  const double box = std::hypot(e.rx, e.ry);
  if (box >= c) return Eigen::Vector2d(e.rx, e.ry) * (c / box);
  // The wider axis keeps its margin as far as the corner allows, the narrower
  // one takes what is left; both stay >= their semi-axis since box < c.
  // (Lowering both margins alike moved the default arm's frame edge to 0.1
  // deg past its across-the-body key at y = 125 deg, and the thin triangles
  // between them jolted the bodies of figure10.xml by up to 13 cm/frame^2.)
  const bool x_wider = e.rx >= e.ry;
  const double wide = x_wider ? e.rx : e.ry, narrow = x_wider ? e.ry : e.rx;
  const double h_wide = std::min(wide + margin, std::sqrt((c - narrow) * (c + narrow)));
  const double h_narrow =  // (the max: rounding may take the root below `narrow`)
      std::max(narrow, std::min(narrow + margin, std::sqrt((c - h_wide) * (c + h_wide))));
  return x_wider ? Eigen::Vector2d(h_wide, h_narrow) : Eigen::Vector2d(h_narrow, h_wide);
}

const char* ToString(BehaviorEditStatus status) {
  switch (status) {
    case BehaviorEditStatus::kOk: return "ok";
    case BehaviorEditStatus::kDuplicate: return "duplicate";
    case BehaviorEditStatus::kOutsideFrame: return "outside_frame";
    case BehaviorEditStatus::kInvalidInput: return "invalid_input";
    case BehaviorEditStatus::kLayoutMismatch: return "layout_mismatch";
    case BehaviorEditStatus::kUnknownKey: return "unknown_key";
    case BehaviorEditStatus::kFrameKey: return "frame_key";
  }
  return "unknown";
}

const char* ToString(BehaviorStatus status) {
  switch (status) {
    case BehaviorStatus::kOk: return "ok";
    case BehaviorStatus::kClamped: return "clamped";
    case BehaviorStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

BodyBehavior::BodyBehavior(const SwingEllipse& valid_range, const Posture& neutral,
                           const SwivelSearch& default_search, double frame_margin)
    : valid_range_(valid_range),
      frame_margin_(frame_margin),
      neutral_(neutral),
      default_search_(default_search),
      default_swivel_{default_search.initial, default_search.min, default_search.max},
      triangulation_(FrameHalves(valid_range, frame_margin).x(),
                     FrameHalves(valid_range, frame_margin).y()) {
  REACH_ASSERT(neutral_.has_layout(), "the neutral posture needs a layout");
  REACH_ASSERT(neutral_.AllFinite(), "the neutral posture must be finite");
  REACH_ASSERT(ValidSwivel(default_swivel_), "default search needs min <= initial <= max");
  keys_.resize(kFrameVertexCount);
  for (Key& key : keys_) {
    key.posture = neutral_;
    key.swivel = default_swivel_;
  }
}

BehaviorEditStatus BodyBehavior::CheckPosture(const Posture& posture) const {
  if (!posture.SameLayout(neutral_)) return BehaviorEditStatus::kLayoutMismatch;
  if (!posture.AllWithin(kMaxKeyValue)) return BehaviorEditStatus::kInvalidInput;
  return BehaviorEditStatus::kOk;
}

BodyBehavior::Key& BodyBehavior::At(KeyId key) {
  REACH_ASSERT(HasKey(key), "no such key");
  return keys_[static_cast<size_t>(key)];
}

const BodyBehavior::Key& BodyBehavior::At(KeyId key) const {
  REACH_ASSERT(HasKey(key), "no such key");
  return keys_[static_cast<size_t>(key)];
}

AddKeyResult BodyBehavior::Add(const Eigen::Vector2d& swing, const Posture& posture,
                               const SwivelParams* swivel) {
  AddKeyResult result;
  result.status = CheckPosture(posture);
  if (result.status != BehaviorEditStatus::kOk) return result;
  if (swivel && !ValidSwivel(*swivel)) {
    result.status = BehaviorEditStatus::kInvalidInput;
    return result;
  }
  const InsertResult inserted = triangulation_.Insert(swing);
  result.status = FromTriangulation(inserted.status);
  result.key = inserted.vertex;
  if (inserted.status != TriangulationStatus::kOk) return result;
  if (keys_.size() <= static_cast<size_t>(inserted.vertex)) {
    keys_.resize(static_cast<size_t>(inserted.vertex) + 1);
  }
  Key& key = keys_[static_cast<size_t>(inserted.vertex)];
  key.posture = posture;
  key.has_swivel = swivel != nullptr;
  key.swivel = swivel ? *swivel : default_swivel_;
  return result;
}

AddKeyResult BodyBehavior::AddKey(const Eigen::Vector2d& swing, const Posture& posture) {
  return Add(swing, posture, nullptr);
}

AddKeyResult BodyBehavior::AddKey(const Eigen::Vector2d& swing, const Posture& posture,
                                  const SwivelParams& swivel) {
  return Add(swing, posture, &swivel);
}

BehaviorEditStatus BodyBehavior::RemoveKey(KeyId key) {
  const BehaviorEditStatus status = FromTriangulation(triangulation_.Remove(key));
  if (status == BehaviorEditStatus::kOk) keys_[static_cast<size_t>(key)] = Key{};
  return status;
}

BehaviorEditStatus BodyBehavior::MoveKey(KeyId key, const Eigen::Vector2d& swing) {
  return FromTriangulation(triangulation_.Move(key, swing));
}

BehaviorEditStatus BodyBehavior::SetPosture(KeyId key, const Posture& posture) {
  if (!HasKey(key)) return BehaviorEditStatus::kUnknownKey;
  const BehaviorEditStatus status = CheckPosture(posture);
  if (status == BehaviorEditStatus::kOk) At(key).posture = posture;
  return status;
}

BehaviorEditStatus BodyBehavior::SetSwivel(KeyId key, const SwivelParams& swivel) {
  if (!HasKey(key)) return BehaviorEditStatus::kUnknownKey;
  if (!ValidSwivel(swivel)) return BehaviorEditStatus::kInvalidInput;
  Key& k = At(key);
  k.swivel = swivel;
  k.has_swivel = true;
  return BehaviorEditStatus::kOk;
}

BehaviorEditStatus BodyBehavior::ClearSwivel(KeyId key) {
  if (!HasKey(key)) return BehaviorEditStatus::kUnknownKey;
  Key& k = At(key);
  k.swivel = default_swivel_;
  k.has_swivel = false;
  return BehaviorEditStatus::kOk;
}

BehaviorSample BodyBehavior::MakeSample() const {
  BehaviorSample sample;
  sample.posture = Posture(layout());
  sample.search = default_search_;
  return sample;
}

BehaviorStatus BodyBehavior::Evaluate(const Eigen::Vector2d& s, BehaviorCursor* cursor,
                                      BehaviorSample* out) const {
  REACH_ASSERT(out != nullptr && out->posture.SameLayout(neutral_),
               "Evaluate needs a sample from MakeSample()");
  out->search = default_search_;
  out->steps = 0;
  if (!s.allFinite()) {
    out->posture = neutral_;
    out->keys = {kNoKey, kNoKey, kNoKey};
    out->weights.setZero();
    out->swing.setZero();
    return out->status = BehaviorStatus::kInvalidInput;
  }
  // The closed frame counts as inside, so a clamped s always locates.
  const double hx = triangulation_.half_x(), hy = triangulation_.half_y();
  const Eigen::Vector2d q(std::clamp(s.x(), -hx, hx), std::clamp(s.y(), -hy, hy));
  BehaviorStatus status = q == s ? BehaviorStatus::kOk : BehaviorStatus::kClamped;
  const LocateResult where = triangulation_.Locate(q, cursor ? &cursor->triangle : nullptr);
  out->swing = q;
  out->steps = where.steps;
  if (where.status != TriangulationStatus::kOk) {
    // Not expected after clamping; keep the output valid regardless.
    out->posture = neutral_;
    out->keys = {kNoKey, kNoKey, kNoKey};
    out->weights.setZero();
    return out->status = BehaviorStatus::kInvalidInput;
  }
  const Key& a = keys_[static_cast<size_t>(where.vertices[0])];
  const Key& b = keys_[static_cast<size_t>(where.vertices[1])];
  const Key& c = keys_[static_cast<size_t>(where.vertices[2])];
  const Eigen::Vector3d& w = where.barycentric;
  if (Blend3(a.posture, b.posture, c.posture, w, &out->posture) != PostureStatus::kOk) {
    out->posture = neutral_;
    status = BehaviorStatus::kInvalidInput;
  }
  // Extended behaviors: the swivel params blend with the same weights. The
  // weights are clamped and renormalized as Blend3 does, so the result keeps
  // min <= initial <= max.
  // As in Blend3, around the heaviest key: exact at vertices and where the
  // keys agree (keys without params give exactly the default search).
  const double wk[3] = {std::max(w[0], 0.0), std::max(w[1], 0.0), std::max(w[2], 0.0)};
  const double total = wk[0] + wk[1] + wk[2];
  if (total > 0) {
    const SwivelParams* p[3] = {&a.swivel, &b.swivel, &c.swivel};
    const int m = wk[0] >= wk[1] ? (wk[0] >= wk[2] ? 0 : 2) : (wk[1] >= wk[2] ? 1 : 2);
    const auto blend = [&](double SwivelParams::*field) {
      const double xm = p[m]->*field;
      double v = xm;
      for (int k = 0; k < 3; ++k) {
        if (k != m) v += wk[k] / total * (p[k]->*field - xm);
      }
      return v;
    };
    out->search.min = blend(&SwivelParams::min);
    out->search.max = blend(&SwivelParams::max);
    out->search.initial = std::clamp(blend(&SwivelParams::initial), out->search.min,
                                     out->search.max);
  }
  out->keys = where.vertices;
  out->weights = w;
  return out->status = status;
}

bool BodyBehavior::HasKey(KeyId key) const { return triangulation_.IsAlive(key); }

std::vector<KeyId> BodyBehavior::Keys() const {
  std::vector<KeyId> keys;
  keys.reserve(static_cast<size_t>(KeyCount()));
  for (KeyId k = 0; k < triangulation_.VertexIdEnd(); ++k) {
    if (triangulation_.IsAlive(k)) keys.push_back(k);
  }
  return keys;
}

Eigen::Vector2d BodyBehavior::Swing(KeyId key) const {
  REACH_ASSERT(HasKey(key), "no such key");
  return triangulation_.Position(key);
}

const Posture& BodyBehavior::KeyPosture(KeyId key) const { return At(key).posture; }

bool BodyBehavior::HasSwivel(KeyId key) const { return At(key).has_swivel; }

SwivelParams BodyBehavior::Swivel(KeyId key) const { return At(key).swivel; }

bool TargetSwing(const Eigen::Vector3d& target_bs, Eigen::Vector2d* swing, double* distance) {
  if (!target_bs.allFinite()) return false;
  // Norms from squares lose bits below ~1e-150 and overflow above ~1e150:
  // outside that range the target is scaled by its largest component first.
  const double big = target_bs.cwiseAbs().maxCoeff();
  if (!(big > 0)) return false;
  const bool plain = big >= 1e-150 && big <= 1e150;
  const double d = plain ? target_bs.norm() : big * (target_bs / big).norm();
  const Eigen::Vector3d dir = plain ? Eigen::Vector3d(target_bs / d)
                                    : Eigen::Vector3d((target_bs / big).normalized());
  // z x dir = (-dir.y, dir.x, 0); its length is sin(angle), by hypot: a
  // target a hair off -z has squares that underflow, and a swing longer than pi.
  const Eigen::Vector2d axis(-dir.y(), dir.x());
  const double sin_angle = std::hypot(axis.x(), axis.y());
  const double angle = std::atan2(sin_angle, dir.z());
  if (sin_angle >= 1e-300) {
    *swing = axis * (angle / sin_angle);
  } else if (sin_angle > 0) {
    // angle / sin_angle overflows for a subnormal sin (a target a hair off
    // -z), and the subnormal axis has few bits: its direction from the
    // target's own x and y, scaled to 1.
    const double m = std::max(std::abs(target_bs.x()), std::abs(target_bs.y()));
    *swing = Eigen::Vector2d(-target_bs.y() / m, target_bs.x() / m).normalized() * angle;
  } else {
    *swing = dir.z() > 0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d(kPi, 0.0);
  }
  *distance = d;
  return true;
}

}  // namespace reach
