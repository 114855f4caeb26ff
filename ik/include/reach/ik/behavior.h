// Body behaviors (paper "Body Control", eq. 8): B = {(s_i, p_i)}, key
// postures p_i attached to shoulder swings s_i, triangulated in the swing
// plane; the posture of a swing s is the barycentric blend of the three keys
// of the triangle containing s. Extended behaviors (paper "Extended
// Behaviors"): a key may also carry swivel-search parameters, blended the same
// way.
//
// The triangulation's four frame vertices (outside the valid swing ellipse)
// are keys too: they start with the neutral posture given at construction
// and their postures and swivel parameters can be edited, but they cannot be
// moved or removed.
//
// Editing allocates; Evaluate allocates nothing, throws nothing and, being
// const with a caller-owned cursor, may run on several threads at once on a
// behavior nobody edits.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "reach/ik/limb.h"
#include "reach/ik/limits.h"
#include "reach/ik/math.h"
#include "reach/ik/posture.h"
#include "reach/ik/swivel_search.h"
#include "reach/ik/triangulation.h"

namespace reach {

// Keys are named by their triangulation vertex: stable through moves and
// edits, never reissued. The frame keys are 0..3 (see SwingTriangulation).
using KeyId = VertexId;
inline constexpr KeyId kNoKey = kNoVertex;

// The swivel-search parameters an extended behavior blends (rad), with
// min <= initial <= max, each within kMaxSwivelParam. A blend of such triples
// keeps that order.
// Bounds on what a key holds, so that blends and the weight's interpolation
// stay finite: a swivel beyond a million radians, or a joint value beyond
// 1e150, means nothing (such sums overflowed to a NaN search).
inline constexpr double kMaxSwivelParam = 1e6;
inline constexpr double kMaxKeyValue = 1e150;

struct SwivelParams {
  double initial = Deg(30);
  double min = Deg(-15);
  double max = Deg(130);
};

enum class [[nodiscard]] BehaviorEditStatus : uint8_t {
  kOk,
  kDuplicate,       // another key has exactly this swing
  kOutsideFrame,    // the swing is not strictly inside the frame
  // NaN/Inf swing, a posture value beyond kMaxKeyValue, swivel params out of
  // order or beyond kMaxSwivelParam
  kInvalidInput,
  kLayoutMismatch,  // the posture's layout is not the behavior's
  kUnknownKey,      // no key has this id
  kFrameKey,        // frame keys cannot be moved or removed
};
const char* ToString(BehaviorEditStatus status);  // "ok", "duplicate", ...

struct [[nodiscard]] AddKeyResult {
  BehaviorEditStatus status = BehaviorEditStatus::kInvalidInput;
  KeyId key = kNoKey;  // kOk: the new key; kDuplicate: the key already there
};

enum class [[nodiscard]] BehaviorStatus : uint8_t {
  kOk,
  kClamped,       // s was outside the frame: evaluated at the nearest point of the frame
  kInvalidInput,  // s was NaN/Inf: the result is the neutral posture and default search
};
const char* ToString(BehaviorStatus status);  // "ok", "clamped", "invalid_input"

// Where the last evaluation ended: the walk for the next query starts there,
// so a slowly moving query takes few steps. One cursor per caller (thread).
// Any value is safe (a stale one just starts the walk elsewhere).
struct BehaviorCursor {
  int triangle = -1;
};

// What Evaluate gives. Make it with BodyBehavior::MakeSample (setup time);
// Evaluate then only writes into it.
struct BehaviorSample {
  Posture posture;      // p_B
  SwivelSearch search;  // the behavior's default search with initial/min/max blended
  std::array<KeyId, 3> keys = {kNoKey, kNoKey, kNoKey};  // the triangle's keys
  Eigen::Vector3d weights = Eigen::Vector3d::Zero();     // their barycentric weights
  Eigen::Vector2d swing = Eigen::Vector2d::Zero();       // the swing evaluated (after clamping)
  int steps = 0;  // triangles the walk visited
  BehaviorStatus status = BehaviorStatus::kInvalidInput;
};

class BodyBehavior {
 public:
  // `valid_range`: the shoulder's swing ellipse (eq. 7). The frame is the
  // rectangle (+-half_x, +-half_y) of FrameHalves: it contains the ellipse
  // and its corners stay out of the swing singularity (|s| = pi).
  // `neutral`: gives the layout of every key posture, the frame keys'
  // initial posture and the result of invalid queries; must have a layout and
  // finite values. `default_search`: the search of keys without swivel params.
  // Bad arguments are programmer errors (REACH_ASSERT).
  BodyBehavior(const SwingEllipse& valid_range, const Posture& neutral,
               const SwivelSearch& default_search = DefaultSearch(LimbKind::kRightArm),
               double frame_margin = Deg(20));

  // The frame's corners have a swing of at most kMaxFrameCorner, 10 degrees
  // short of the singularity: half = semi-axis + frame_margin, the margin of
  // the narrower axis lowered as far as that needs (then the wider one's).
  // An ellipse whose bounding box already reaches it is cut by the frame,
  // axes scaled alike: swings beyond are clamped. Returns (half_x, half_y).
  static constexpr double kMaxFrameCorner = kPi - Deg(10);
  static Eigen::Vector2d FrameHalves(const SwingEllipse& valid_range, double frame_margin);

  // Adds the key (swing, posture), without or with its own swivel params.
  AddKeyResult AddKey(const Eigen::Vector2d& swing, const Posture& posture);
  AddKeyResult AddKey(const Eigen::Vector2d& swing, const Posture& posture,
                      const SwivelParams& swivel);
  BehaviorEditStatus RemoveKey(KeyId key);
  BehaviorEditStatus MoveKey(KeyId key, const Eigen::Vector2d& swing);
  BehaviorEditStatus SetPosture(KeyId key, const Posture& posture);
  BehaviorEditStatus SetSwivel(KeyId key, const SwivelParams& swivel);
  BehaviorEditStatus ClearSwivel(KeyId key);  // back to the default search's

  // p_B for the swing s (paper "Body Control"): locate s by walking from the
  // cursor's triangle, blend the three keys with the barycentric weights
  // (Blend3, so masks renormalize per joint), blend their swivel params the
  // same way. s outside the frame is clamped to it (kClamped); NaN/Inf s
  // gives the neutral posture (kInvalidInput). out must come from
  // MakeSample(); cursor may be null (the walk then starts at triangle 0).
  BehaviorStatus Evaluate(const Eigen::Vector2d& s, BehaviorCursor* cursor,
                          BehaviorSample* out) const;
  BehaviorSample MakeSample() const;  // allocates

  // --- Introspection ---
  bool HasKey(KeyId key) const;
  static bool IsFrameKey(KeyId key) { return SwingTriangulation::IsFrameVertex(key); }
  int KeyCount() const { return triangulation_.VertexCount(); }  // frame keys included
  std::vector<KeyId> Keys() const;                                 // frame keys first
  Eigen::Vector2d Swing(KeyId key) const;                          // REACH_ASSERT HasKey
  const Posture& KeyPosture(KeyId key) const;                      // REACH_ASSERT HasKey
  bool HasSwivel(KeyId key) const;  // the key carries its own swivel params
  SwivelParams Swivel(KeyId key) const;  // its own params, or the default search's
  const Posture& neutral() const { return neutral_; }
  const std::shared_ptr<const PostureLayout>& layout() const { return neutral_.layout(); }
  const SwivelSearch& default_search() const { return default_search_; }
  const SwingEllipse& valid_range() const { return valid_range_; }
  // The margin given to the constructor (FrameHalves may give an axis less).
  double frame_margin() const { return frame_margin_; }
  const SwingTriangulation& triangulation() const { return triangulation_; }

 private:
  struct Key {
    Posture posture;
    SwivelParams swivel;  // the default search's when !has_swivel
    bool has_swivel = false;
  };
  BehaviorEditStatus CheckPosture(const Posture& posture) const;
  AddKeyResult Add(const Eigen::Vector2d& swing, const Posture& posture,
                   const SwivelParams* swivel);
  Key& At(KeyId key);
  const Key& At(KeyId key) const;

  SwingEllipse valid_range_;
  double frame_margin_;
  Posture neutral_;
  SwivelSearch default_search_;
  SwivelParams default_swivel_;
  SwingTriangulation triangulation_;
  std::vector<Key> keys_;  // by KeyId; entries of removed keys are dropped (no layout)
};

// The shoulder swing s and distance d of a target in the shoulder (limb base)
// frame (paper "Overall Method"): s is the swing (2D axis-angle in x-y) that
// turns +z onto the target's direction, d = |target|. At -z the axis is x
// (s = (pi, 0)). Returns false, leaving the outputs alone, for a target at the
// base or with non-finite coordinates.
bool TargetSwing(const Eigen::Vector3d& target_bs, Eigen::Vector2d* swing, double* distance);

}  // namespace reach
