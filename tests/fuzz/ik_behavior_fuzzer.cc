// libFuzzer target: a body behavior (paper eq. 8) edited and evaluated with
// arbitrary doubles. A sequence of operations (add, remove, move, set
// posture, set or clear swivel params, evaluate) runs on one BodyBehavior;
// after each the fuzzer checks what the headers promise:
//   - edit statuses match the input (non-finite, a swing coordinate below
//     kMinCoordinate, a value beyond kMaxKeyValue or a swivel beyond
//     kMaxSwivelParam -> invalid_input, outside the frame -> outside_frame, frame keys and unknown ids refused, a
//     duplicate names the key already there) and the key set follows;
//   - the swing triangulation stays a Delaunay triangulation of the frame:
//     counter-clockwise triangles, mutual neighbours, 2 (V - 3) triangles, no
//     vertex strictly inside a circumcircle (brute force, exact predicates);
//   - Evaluate gives barycentric weights in [0, 1] summing to 1 that
//     reproduce the (clamped) swing from the keys' swings, the Blend3 of the
//     three key postures (masks renormalized), swivel params in order, the
//     same posture from any cursor (to 1e-9 of the located keys' values),
//     and the neutral posture for NaN/Inf;
//   - the posture helpers (Lerp, InterpBehavior, MergeArmPostures) and the
//     weight function never produce NaN and report bad parameters.
// Input layout: the behavior's construction parameters, then one operation
// per leading byte (fuzz_input.h encoding), at most kMaxOps.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "fuzz_input.h"
#include "reach/ik/behavior.h"
#include "reach/ik/posture.h"
#include "reach/ik/predicates.h"
#include "reach/ik/swivel_search.h"
#include "reach/ik/triangulation.h"
#include "reach/ik/two_arm.h"
#include "reach/ik/weight.h"

namespace reach::fuzz {
namespace {

constexpr int kMaxOps = 96;
constexpr int kMaxKeys = 40;  // keeps the brute-force Delaunay check cheap

const std::shared_ptr<const PostureLayout>& Layout() {
  static const std::shared_ptr<const PostureLayout> layout = PostureLayout::Create(
      {{"pelvis.translation", JointType::kRootTranslation},
       {"spine", JointType::kBall},
       {"elbow", JointType::kEuler2},
       {"knee", JointType::kHinge}});
  return layout;
}

// A posture with a mask from the input; values anywhere (NaN included) when
// `any`, else finite.
Posture ReadPosture(FuzzReader& in, bool any) {
  Posture p(Layout());
  const uint8_t mask = in.Byte();
  for (int j = 0; j < p.joint_count(); ++j) {
    if (!((mask >> j) & 1)) continue;
    double v[3];
    const int n = Layout()->size(j);
    for (int i = 0; i < n; ++i) {
      v[i] = any ? in.Any(-1.0, 1.0) : in.Finite(-1.0, 1.0);
    }
    p.SetValues(j, std::span<const double>(v, static_cast<size_t>(n)));
  }
  return p;
}

SwivelParams ReadSwivel(FuzzReader& in) {
  SwivelParams s;
  s.initial = in.Any(-1.0, 2.5);
  s.min = in.Any(-1.0, 1.0);
  s.max = in.Any(0.5, 2.5);
  return s;
}

// behavior.h: in order and each within kMaxSwivelParam (NaN never is).
bool ValidSwivel(const SwivelParams& p) {
  auto within = [](double v) { return std::abs(v) <= kMaxSwivelParam; };
  return within(p.initial) && within(p.min) && within(p.max) && p.min <= p.initial &&
         p.initial <= p.max;
}

// behavior.h: key values are refused beyond kMaxKeyValue (and NaN/Inf).
bool ValidPosture(const Posture& p) { return p.AllWithin(kMaxKeyValue); }

bool StrictlyInside(const SwingTriangulation& t, const Eigen::Vector2d& s) {
  return s.allFinite() && std::abs(s.x()) < t.half_x() && std::abs(s.y()) < t.half_y();
}

// A key id: mostly a live one, sometimes a frame key, a removed one or junk.
KeyId PickKey(FuzzReader& in, const BodyBehavior& b) {
  const uint8_t how = in.Byte();
  if (how < 200) {
    const std::vector<KeyId> keys = b.Keys();
    return keys[in.Byte() % keys.size()];
  }
  return static_cast<KeyId>(in.Int(-3, 300));
}

Eigen::Vector2d ReadSwing(FuzzReader& in, const BodyBehavior& b) {
  const double hx = b.triangulation().half_x(), hy = b.triangulation().half_y();
  const double x = in.Any(-1.1 * hx, 1.1 * hx);
  return Eigen::Vector2d(x, in.Any(-1.1 * hy, 1.1 * hy));
}

// triangulation.h: a key swing AddKey/MoveKey accept: finite, each
// coordinate 0 or at least kMinCoordinate in magnitude (smaller ones are
// beyond the exact predicates' range).
bool ValidKeySwing(const Eigen::Vector2d& s) {
  auto ok = [](double c) { return c == 0 || std::abs(c) >= kMinCoordinate; };
  return s.allFinite() && ok(s.x()) && ok(s.y());
}

void CheckTriangulation(const SwingTriangulation& t) {
  const int v = t.VertexCount();
  const int n = t.TriangleCount();
  FUZZ_CHECK(n == 2 * (v - 3), "%d triangles for %d vertices", n, v);
  double area = 0;
  std::vector<VertexId> live;
  for (VertexId id = 0; id < t.VertexIdEnd(); ++id) {
    if (t.IsAlive(id)) live.push_back(id);
  }
  FUZZ_CHECK(static_cast<int>(live.size()) == v, "%zu live ids, VertexCount %d", live.size(), v);
  for (int i = 0; i < n; ++i) {
    const std::array<VertexId, 3> tri = t.Triangle(i);
    for (VertexId id : tri) FUZZ_CHECK(t.IsAlive(id), "triangle %d has dead vertex %d", i, id);
    const Eigen::Vector2d a = t.Position(tri[0]), b = t.Position(tri[1]), c = t.Position(tri[2]);
    const double o = Orient2d(a, b, c);
    FUZZ_CHECK(o > 0, "triangle %d (%d %d %d) is not counter-clockwise: %g", i, tri[0], tri[1],
               tri[2], o);
    area += 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    for (int k = 0; k < 3; ++k) {
      const int m = t.Neighbor(i, k);
      if (m < 0) continue;
      FUZZ_CHECK(m < n, "neighbour %d of triangle %d out of range", m, i);
      bool back = false;
      for (int l = 0; l < 3; ++l) back = back || t.Neighbor(m, l) == i;
      FUZZ_CHECK(back, "triangle %d -> %d is not mutual", i, m);
    }
    for (VertexId id : live) {
      if (id == tri[0] || id == tri[1] || id == tri[2]) continue;
      const double ic = InCircle(a, b, c, t.Position(id));
      FUZZ_CHECK(ic <= 0, "vertex %d strictly inside the circumcircle of triangle %d (%d %d %d)",
                 id, i, tri[0], tri[1], tri[2]);
    }
  }
  const double frame = 4 * t.half_x() * t.half_y();
  FUZZ_CHECK(std::abs(area - frame) <= 1e-9 * frame, "triangles cover %.17g of %.17g", area,
             frame);
}

// Blend3's documented result for joint j with the located keys and weights.
void CheckBlend(const BodyBehavior& b, const BehaviorSample& s) {
  const Posture* keys[3];
  for (int k = 0; k < 3; ++k) keys[k] = &b.KeyPosture(s.keys[static_cast<size_t>(k)]);
  const Posture& out = s.posture;
  for (int j = 0; j < out.joint_count(); ++j) {
    double total = 0;
    for (int k = 0; k < 3; ++k) {
      if (keys[k]->is_set(j) && s.weights[k] > 0) total += s.weights[k];
    }
    if (!(total > 0)) {
      FUZZ_CHECK(!out.is_set(j), "joint %d set though no weighted key sets it", j);
      continue;
    }
    FUZZ_CHECK(out.is_set(j), "joint %d unset though a weighted key sets it", j);
    const std::span<const double> got = out.values(j);
    for (size_t i = 0; i < got.size(); ++i) {
      double want = 0, scale = 0;
      for (int k = 0; k < 3; ++k) {
        if (!keys[k]->is_set(j) || !(s.weights[k] > 0)) continue;
        const double x = keys[k]->values(j)[i];
        want += s.weights[k] / total * x;
        scale = std::max(scale, std::abs(x));
      }
      FUZZ_CHECK(std::abs(got[i] - want) <= 1e-12 + 1e-9 * scale,
                 "joint %d value %zu: %.17g, blend of the keys %.17g", j, i, got[i], want);
    }
  }
}

void CheckEvaluate(const BodyBehavior& b, const Eigen::Vector2d& s, BehaviorCursor* cursor,
                   BehaviorSample* sample, BehaviorSample* fresh) {
  const BehaviorStatus status = b.Evaluate(s, cursor, sample);
  FUZZ_CHECK(status == sample->status, "returned %s, stored %s", ToString(status),
             ToString(sample->status));
  const SwivelSearch& def = b.default_search();
  FUZZ_CHECK(sample->search.step == def.step && sample->search.growth == def.growth &&
                 sample->search.max_tests == def.max_tests,
             "the search's step, growth or max_tests changed");
  FUZZ_CHECK(std::isfinite(sample->search.initial) && sample->search.min <= sample->search.initial &&
                 sample->search.initial <= sample->search.max,
             "search params out of order: %.17g <= %.17g <= %.17g", sample->search.min,
             sample->search.initial, sample->search.max);
  FUZZ_CHECK(sample->posture.AllFinite(), "posture not finite");
  if (!s.allFinite()) {
    FUZZ_CHECK(status == BehaviorStatus::kInvalidInput, "NaN swing gave %s", ToString(status));
    FUZZ_CHECK(sample->posture.values() == b.neutral().values() &&
                   sample->posture.mask() == b.neutral().mask(),
               "NaN swing did not give the neutral posture");
    return;
  }
  const SwingTriangulation& t = b.triangulation();
  const bool inside = std::abs(s.x()) <= t.half_x() && std::abs(s.y()) <= t.half_y();
  FUZZ_CHECK(status == (inside ? BehaviorStatus::kOk : BehaviorStatus::kClamped),
             "swing (%.17g, %.17g) in frame %.17g x %.17g gave %s", s.x(), s.y(), t.half_x(),
             t.half_y(), ToString(status));
  const Eigen::Vector2d q(std::clamp(s.x(), -t.half_x(), t.half_x()),
                          std::clamp(s.y(), -t.half_y(), t.half_y()));
  FUZZ_CHECK(sample->swing == q, "evaluated swing is not the clamped one");
  double sum = 0;
  Eigen::Vector2d rebuilt = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k) {
    const KeyId key = sample->keys[static_cast<size_t>(k)];
    FUZZ_CHECK(b.HasKey(key), "located key %d is not live", key);
    const double w = sample->weights[k];
    FUZZ_CHECK(w >= 0 && w <= 1, "weight %d is %.17g", k, w);
    sum += w;
    rebuilt += w * b.Swing(key);
  }
  FUZZ_CHECK(std::abs(sum - 1) <= 1e-12, "weights sum to %.17g", sum);
  const double size = t.half_x() + t.half_y();
  FUZZ_CHECK((rebuilt - q).norm() <= 1e-9 * size, "weights rebuild (%.17g, %.17g) for (%.17g, %.17g)",
             rebuilt.x(), rebuilt.y(), q.x(), q.y());
  CheckBlend(b, *sample);

  // Any cursor gives the same posture (on an edge, either side agrees),
  // joint by joint. Exception: a masked joint that only keys of vanishing
  // weight set on one side. Blend3 renormalizes a joint over the keys that
  // set it, so on an edge one side can give such a joint a key's full value
  // (weight 1e-66 > 0) and the other leave it unset (weight exactly 0): the
  // renormalization is discontinuous there by design
  // (BodyBehavior.RenormalizesMaskedJointsOverTheKeysThatSetThem).
  // The cursor-free evaluation of the same swing, for comparison.
  static_cast<void>(b.Evaluate(s, nullptr, fresh));
  auto setting_weight = [&](const BehaviorSample& x, int j) {
    double w = 0;
    for (int k = 0; k < 3; ++k) {
      if (b.KeyPosture(x.keys[static_cast<size_t>(k)]).is_set(j)) w += std::max(x.weights[k], 0.0);
    }
    return w;
  };
  // The tolerance scales by the values of the keys located on either side,
  // not by the output posture: the weights are exact only to rounding (Locate
  // takes orientations within a tolerance of the triangle's area), and a
  // weight error e moves the blend by e times the keys' spread. On the edge
  // between a key at y = 5e-62 and one at y = -3e-31 holding 3.5e72
  // (corpus/ik_behavior/crash-cursor-jump-huge-key-values), s = 0 is 1.5e-31
  // of the way: one side weights the far key 1.5e-31, the exact barycentric
  // weight, and the other 0 (below Locate's tolerance). The postures differ by
  // 5e41, a 1.5e-31 fraction of the keys' values, while the output itself
  // (the near key's value) can be small. CheckBlend scales the same way.
  auto key_scale = [&](const BehaviorSample& x, int j) {
    double m = 0;
    for (int k = 0; k < 3; ++k) {
      const Posture& key = b.KeyPosture(x.keys[static_cast<size_t>(k)]);
      if (!key.is_set(j)) continue;
      for (double v : key.values(j)) m = std::max(m, std::abs(v));
    }
    return m;
  };
  for (int j = 0; j < sample->posture.joint_count(); ++j) {
    if (std::min(setting_weight(*sample, j), setting_weight(*fresh, j)) < 1e-9) continue;
    const double scale = 1 + std::max(key_scale(*sample, j), key_scale(*fresh, j));
    FUZZ_CHECK(fresh->posture.is_set(j) == sample->posture.is_set(j),
               "cursor changes the mask of joint %d", j);
    const std::span<const double> a = sample->posture.values(j), c = fresh->posture.values(j);
    for (size_t i = 0; i < a.size(); ++i) {
      FUZZ_CHECK(std::abs(a[i] - c[i]) <= 1e-9 * scale,
                 "cursor changes joint %d by %.3g: keys %d %d %d weights %.17g %.17g %.17g, "
                 "from no cursor keys %d %d %d weights %.17g %.17g %.17g",
                 j, std::abs(a[i] - c[i]), sample->keys[0], sample->keys[1], sample->keys[2],
                 sample->weights[0], sample->weights[1], sample->weights[2], fresh->keys[0],
                 fresh->keys[1], fresh->keys[2], fresh->weights[0], fresh->weights[1],
                 fresh->weights[2]);
    }
  }
}

void CheckHelpers(FuzzReader& in, const BodyBehavior& b, const BehaviorSample& sample) {
  // p_bh = interp(p_init, p_B, u), u from the weight function.
  WeightFunction f;
  f.kind = static_cast<WeightKind>(in.Int(0, 2));
  if (in.Bool()) f.arm_length = in.Any(0, 1);
  if (in.Bool()) f.k = in.Any(0, 1);
  if (in.Bool()) f.constant = in.Any(0, 1);
  const double d = in.Any(-0.5, 1.5);
  double u = 0.5;
  const WeightStatus ws = EvaluateWeight(f, d, &u);
  FUZZ_TRACE("EvaluateWeight(%s a %a k %a constant %a, d %a) = %s %a\n", ToString(f.kind),
             f.arm_length, f.k, f.constant, d, ToString(ws), u);
  if (ws == WeightStatus::kOk) {
    FUZZ_CHECK(u >= 0 && u <= 1, "weight %.17g of d %.17g", u, d);
  } else {
    FUZZ_CHECK(u == 0, "failed weight left u = %.17g", u);
    FUZZ_CHECK(!IsValid(f) || !std::isfinite(d), "weight failed on valid input");
  }
  if (in.Bool()) u = in.Any(-0.5, 1.5);
  Posture out(Layout());
  const PostureStatus ps = InterpBehavior(b.neutral(), sample.posture, u, &out);
  FUZZ_CHECK(ps == (std::isfinite(u) ? PostureStatus::kOk : PostureStatus::kInvalidInput),
             "InterpBehavior(u = %.17g) gave %s", u, ToString(ps));
  FUZZ_CHECK(out.AllFinite() && out.all_set(), "interp output not finite or not full");

  const double right = in.Any(-0.5, 1.5);
  const PostureStatus ms = MergeArmPostures(b.neutral(), sample.posture, right, &out);
  FUZZ_CHECK(ms == (std::isfinite(right) ? PostureStatus::kOk : PostureStatus::kInvalidInput),
             "MergeArmPostures(%.17g) gave %s", right, ToString(ms));
  FUZZ_CHECK(out.AllFinite(), "merge output not finite");

  // Blend3 with arbitrary weights.
  const Eigen::Vector3d w(in.Any(-0.5, 1.5), in.Any(-0.5, 1.5), in.Any(-0.5, 1.5));
  const Posture other = ReadPosture(in, false);
  const PostureStatus bs = Blend3(b.neutral(), sample.posture, other, w, &out);
  const bool valid = w.allFinite() && (std::max(w[0], 0.0) + std::max(w[1], 0.0) +
                                       std::max(w[2], 0.0)) > 0;
  if (valid) FUZZ_CHECK(bs == PostureStatus::kOk, "Blend3 refused weights");
  FUZZ_CHECK(out.AllFinite(), "Blend3 output not finite");
}

}  // namespace
}  // namespace reach::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace reach;
  using namespace reach::fuzz;
  FuzzReader in(data, size);

  const SwingEllipse range{in.Finite(0.01, 3.2), in.Finite(0.01, 3.2)};
  Posture neutral(Layout());
  for (int j = 0; j < neutral.joint_count(); ++j) {
    double v[3];
    const int n = Layout()->size(j);
    for (int i = 0; i < n; ++i) v[i] = in.Finite(-0.5, 0.5);
    neutral.SetValues(j, std::span<const double>(v, static_cast<size_t>(n)));
  }
  SwivelSearch search = DefaultSearch(LimbKind::kRightArm);
  if (in.Bool()) {
    search.min = in.Finite(-2, 0);
    search.max = in.Finite(0, 2);
    search.initial = in.Finite(search.min, search.max);
  }
  const double margin = in.Finite(1e-3, 1.0);
  FUZZ_TRACE("BodyBehavior(range %a %a, margin %a)\n", range.rx, range.ry, margin);
  BodyBehavior b(range, neutral, search, margin);
  FUZZ_TRACE("  frame %a x %a\n", b.triangulation().half_x(), b.triangulation().half_y());
  BehaviorSample sample = b.MakeSample(), fresh = b.MakeSample();
  BehaviorCursor cursor;
  cursor.triangle = in.Int(-2, 8);

  for (int op = 0; op < kMaxOps && !in.empty(); ++op) {
    const SwingTriangulation& t = b.triangulation();
    switch (in.Byte() % 8) {
      case 0:
      case 1: {  // add a key
        if (b.KeyCount() >= kMaxKeys) break;
        const Eigen::Vector2d s = ReadSwing(in, b);
        const Posture p = ReadPosture(in, true);
        const bool with_swivel = in.Bool();
        const SwivelParams sw = ReadSwivel(in);
        const int before = b.KeyCount();
        FUZZ_TRACE("AddKey(%a, %a)%s\n", s.x(), s.y(), with_swivel ? " with swivel" : "");
        const AddKeyResult r = with_swivel ? b.AddKey(s, p, sw) : b.AddKey(s, p);
        FUZZ_TRACE("  = %s key %d\n", ToString(r.status), r.key);
        const bool bad = !ValidPosture(p) || (with_swivel && !ValidSwivel(sw)) || !ValidKeySwing(s);
        if (bad) {
          FUZZ_CHECK(r.status == BehaviorEditStatus::kInvalidInput, "bad key gave %s",
                     ToString(r.status));
        } else if (!StrictlyInside(t, s)) {
          FUZZ_CHECK(r.status == BehaviorEditStatus::kOutsideFrame, "outside key gave %s",
                     ToString(r.status));
        } else if (r.status == BehaviorEditStatus::kDuplicate) {
          FUZZ_CHECK(b.HasKey(r.key) && b.Swing(r.key) == s, "duplicate names key %d", r.key);
        } else {
          FUZZ_CHECK(r.status == BehaviorEditStatus::kOk && b.HasKey(r.key) &&
                         b.Swing(r.key) == s && b.KeyCount() == before + 1 &&
                         b.HasSwivel(r.key) == with_swivel,
                     "add gave %s key %d", ToString(r.status), r.key);
        }
        if (r.status != BehaviorEditStatus::kOk) {
          FUZZ_CHECK(b.KeyCount() == before, "a failed add changed the key count");
        }
        break;
      }
      case 2: {  // remove a key
        const KeyId k = PickKey(in, b);
        const bool live = b.HasKey(k);
        const int before = b.KeyCount();
        FUZZ_TRACE("RemoveKey(%d)\n", k);
        const BehaviorEditStatus st = b.RemoveKey(k);
        const BehaviorEditStatus want = !live                    ? BehaviorEditStatus::kUnknownKey
                                        : BodyBehavior::IsFrameKey(k) ? BehaviorEditStatus::kFrameKey
                                                                      : BehaviorEditStatus::kOk;
        FUZZ_CHECK(st == want, "remove %d gave %s", k, ToString(st));
        FUZZ_CHECK(b.KeyCount() == before - (st == BehaviorEditStatus::kOk ? 1 : 0),
                   "remove changed the count wrongly");
        if (st == BehaviorEditStatus::kOk) FUZZ_CHECK(!b.HasKey(k), "removed key still live");
        break;
      }
      case 3: {  // move a key
        const KeyId k = PickKey(in, b);
        const Eigen::Vector2d s = ReadSwing(in, b);
        const bool live = b.HasKey(k);
        const Eigen::Vector2d old = live ? b.Swing(k) : Eigen::Vector2d::Zero();
        FUZZ_TRACE("MoveKey(%d, %a, %a)\n", k, s.x(), s.y());
        const BehaviorEditStatus st = b.MoveKey(k, s);
        if (!live) {
          FUZZ_CHECK(st == BehaviorEditStatus::kUnknownKey, "move of dead %d gave %s", k,
                     ToString(st));
        } else if (BodyBehavior::IsFrameKey(k)) {
          FUZZ_CHECK(st == BehaviorEditStatus::kFrameKey, "move of frame key gave %s",
                     ToString(st));
        } else if (st == BehaviorEditStatus::kOk) {
          FUZZ_CHECK(ValidKeySwing(s) && StrictlyInside(t, s) && b.Swing(k) == s,
                     "move ok but key not at target (or a refused swing)");
        } else {
          FUZZ_CHECK(b.Swing(k) == old, "a failed move (%s) moved the key", ToString(st));
          if (!ValidKeySwing(s)) {
            FUZZ_CHECK(st == BehaviorEditStatus::kInvalidInput, "NaN or tiny move gave %s",
                       ToString(st));
          } else if (!StrictlyInside(t, s)) {
            FUZZ_CHECK(st == BehaviorEditStatus::kOutsideFrame, "outside move gave %s",
                       ToString(st));
          } else {
            FUZZ_CHECK(st == BehaviorEditStatus::kDuplicate, "move inside gave %s",
                       ToString(st));
          }
        }
        break;
      }
      case 4: {  // replace a key's posture
        const KeyId k = PickKey(in, b);
        const Posture p = ReadPosture(in, true);
        const BehaviorEditStatus st = b.SetPosture(k, p);
        const BehaviorEditStatus want = !b.HasKey(k)      ? BehaviorEditStatus::kUnknownKey
                                        : !ValidPosture(p) ? BehaviorEditStatus::kInvalidInput
                                                         : BehaviorEditStatus::kOk;
        FUZZ_CHECK(st == want, "set posture gave %s", ToString(st));
        break;
      }
      case 5: {  // swivel params
        const KeyId k = PickKey(in, b);
        if (in.Bool()) {
          const BehaviorEditStatus st = b.ClearSwivel(k);
          FUZZ_CHECK(st == (b.HasKey(k) ? BehaviorEditStatus::kOk : BehaviorEditStatus::kUnknownKey),
                     "clear swivel gave %s", ToString(st));
        } else {
          const SwivelParams sw = ReadSwivel(in);
          const BehaviorEditStatus st = b.SetSwivel(k, sw);
          const BehaviorEditStatus want = !b.HasKey(k)        ? BehaviorEditStatus::kUnknownKey
                                          : !ValidSwivel(sw) ? BehaviorEditStatus::kInvalidInput
                                                             : BehaviorEditStatus::kOk;
          FUZZ_CHECK(st == want, "set swivel gave %s", ToString(st));
        }
        break;
      }
      default: {  // evaluate
        if (in.Bool()) cursor.triangle = in.Int(-2, 100);
        Eigen::Vector2d s = ReadSwing(in, b);
        if (in.Bool() && b.KeyCount() > 0) {  // exactly at a key, or on an edge
          const std::vector<KeyId> keys = b.Keys();
          const Eigen::Vector2d a = b.Swing(keys[in.Byte() % keys.size()]);
          const Eigen::Vector2d c = b.Swing(keys[in.Byte() % keys.size()]);
          s = a + in.Finite(0, 1) * (c - a);
        }
        FUZZ_TRACE("Evaluate(%a, %a) cursor %d\n", s.x(), s.y(), cursor.triangle);
        CheckEvaluate(b, s, &cursor, &sample, &fresh);
        break;
      }
    }
    if (op % 8 == 7) CheckTriangulation(b.triangulation());
  }
  CheckTriangulation(b.triangulation());
  const Eigen::Vector2d last(in.Any(-1, 1), in.Any(-1, 1));
  FUZZ_TRACE("Evaluate(%a, %a) cursor %d\n", last.x(), last.y(), cursor.triangle);
  CheckEvaluate(b, last, &cursor, &sample, &fresh);
  CheckHelpers(in, b, sample);
  return 0;
}
