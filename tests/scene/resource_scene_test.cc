// The shipped scenes (resources/scenes) play as intended: every task's hand
// arrives on its goal with the feet planted (a grasp takes its body, a place
// lets it go), and the body follows the hands
// without a jolt, from the start of a reach out of the relaxed arm to the
// return after a hold.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "reach/scene/export.h"
#include "reach/scene/recorder.h"
#include "reach/scene/scene.h"

namespace reach {
namespace {

const std::string kScenes = REACH_SOURCE_DIR "/resources/scenes";
const char* const kNames[] = {"figure10", "figure11", "default"};

struct Played {
  std::shared_ptr<const Scene> scene;
  SceneRecording recording;
};

// Each scene is played once for all the tests.
const Played& Play(const std::string& name) {
  static std::map<std::string, Played> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    Played p;
    p.scene = std::make_shared<const Scene>(LoadScene(kScenes + "/" + name + ".xml"));
    p.recording = RunScene(p.scene);
    it = cache.emplace(name, std::move(p)).first;
  }
  return it->second;
}

TEST(ResourceScene, EveryTaskArrivesOnItsGoalWithTheFeetPlanted) {
  for (const char* name : kNames) {
    const Played& p = Play(name);
    ASSERT_FALSE(p.scene->tasks.empty()) << name;
    for (size_t i = 0; i < p.scene->tasks.size(); ++i) {
      const SceneTask& t = p.scene->tasks[i];
      SCOPED_TRACE(std::string(name) + ".xml:" + std::to_string(t.line));
      // A grasp arrives when it takes its body, a place when it lets it go.
      if (t.kind != TaskDesc::Kind::kReach) {
        const auto ev = std::find_if(p.recording.events.begin(), p.recording.events.end(),
                                     [&](const HandEvent& e) { return e.task == static_cast<int>(i); });
        ASSERT_NE(ev, p.recording.events.end());
        EXPECT_EQ(ev->status, GraspStatus::kOk) << ToString(ev->status);
        if (t.kind != TaskDesc::Kind::kPlace) continue;
      }
      const double arrived = t.start + t.target.duration + 0.1;
      const FrameReport* at = nullptr;
      for (const FrameReport& f : p.recording.report)
        if (at == nullptr && f.character == t.character && f.time >= arrived) at = &f;
      ASSERT_NE(at, nullptr);
      const HandReport& h = at->hands[t.hand == Hand::kRight ? 0 : 1];
      EXPECT_TRUE(h.active);
      EXPECT_TRUE(h.arrived);
      EXPECT_EQ(h.status, LimbStatus::kReached) << ToString(h.status);
      EXPECT_LT((h.achieved_ws - t.target.position_ws).norm(), 1e-6);
      EXPECT_LT(at->feet_error, 1e-6);
      EXPECT_GT(at->weight_used, 0.1);  // the body behavior takes part
    }
  }
}

// A jolt is a change of velocity within one frame. In every shipped scene
// the pelvis and the head change velocity by under 3 cm/frame^2 at 30 fps,
// also where a reach starts toward a key posture other than p_init's, where
// a hold ends by clearing the target and where a reach crosses key
// triangles; and they do move.
TEST(ResourceScene, BodyFollowsTheHandsWithoutAJolt) {
  for (const char* name : kNames) {
    const Played& p = Play(name);
    for (size_t c = 0; c < p.recording.motions.size(); ++c) {
      const std::vector<std::vector<Transform>>& frames = p.recording.motions[c].frames;
      const Skeleton& s = *p.recording.motions[c].skeleton;
      const SceneCharacter& sc = p.scene->characters[c];
      const PostureLayout& layout = *sc.setup.behaviors[0]->layout();
      for (const int j : {s.Find(layout.name(0).substr(0, layout.name(0).find('.'))), s.Find(layout.name(6))}) {
        ASSERT_GE(j, 0);
        SCOPED_TRACE(std::string(name) + " " + sc.name + " " + s.name(j));
        auto at = [&](size_t f) {
          Transform t = frames[f][static_cast<size_t>(j)];
          for (int q = s.parent(j); q >= 0; q = s.parent(q)) t = frames[f][static_cast<size_t>(q)] * t;
          return t.translation;
        };
        double moved = 0;
        for (size_t f = 1; f + 1 < frames.size(); ++f) {
          ASSERT_LT((at(f + 1) - 2 * at(f) + at(f - 1)).norm(), 0.03) << "frame " << f;
          moved = std::max(moved, (at(f) - at(0)).norm());
        }
        EXPECT_GT(moved, 0.01);  // and the body did move
      }
    }
  }
}

}  // namespace
}  // namespace reach
