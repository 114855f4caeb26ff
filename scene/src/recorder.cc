// SceneRecorder: play a scene, record each frame, hand it to the sinks.
#include "reach/scene/recorder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace reach {

void RecordingSink::Begin(const Scene&, int) {}
void RecordingSink::Frame(const RecordedFrame&) {}

SceneRecorder::SceneRecorder(std::shared_ptr<const Scene> scene, const RecorderOptions& options)
    : scene_(std::move(scene)), options_(options) {
  dt_ = 1.0 / scene_->output.fps;
  const double end = options_.end_time >= 0 ? std::min(options_.end_time, scene_->end_time) : scene_->end_time;
  const RunSteps counted = CountRunSteps(*scene_, end);
  if (!counted.ok()) throw std::invalid_argument(scene_->file + ": " + counted.error);
  steps_ = counted.steps;
  if (options_.max_frames > 0) steps_ = std::min(steps_, options_.max_frames - 1);
  steps_ = std::max(steps_, 0);
}

void SceneRecorder::Add(std::unique_ptr<RecordingSink> sink) { sinks_.push_back(std::move(sink)); }

// Every character's local pose, the roots' frames in world space (the
// placement applied), so that several characters' motions line up.
void SceneRecorder::Record(SceneRun& run, int index, SceneRecording* rec) {
  const size_t count = scene_->characters.size();
  for (size_t c = 0; c < count; ++c) {
    const Entity e = run.entity(static_cast<int>(c));
    const CharacterComponent* cc = run.world().Get<CharacterComponent>(e);
    std::vector<Transform> local = cc->pose.local;
    const Skeleton& s = cc->character->skeleton();
    for (int j = 0; j < s.joint_count(); ++j)
      if (s.parent(j) < 0) local[static_cast<size_t>(j)] = cc->model_to_world * local[static_cast<size_t>(j)];
    rec->motions[c].frames.push_back(std::move(local));
    if (index > 0) rec->report.push_back(ReportFrame(run.world(), e, static_cast<int>(c), run.time()));
  }
}

SceneRecording SceneRecorder::Run() {
  const int frames = frame_count();
  for (const std::unique_ptr<RecordingSink>& sink : sinks_) sink->Begin(*scene_, frames);
  SceneRecording rec;
  const size_t count = scene_->characters.size();
  rec.motions.resize(count);
  for (size_t c = 0; c < count; ++c) {
    rec.motions[c].skeleton = scene_->characters[c].setup.character->shared_skeleton();
    rec.motions[c].frame_time = dt_;
    rec.motions[c].frames.reserve(static_cast<size_t>(frames));
    rec.names.push_back(scene_->characters[c].name);
  }
  rec.report.reserve(static_cast<size_t>(steps_) * count);
  SceneRun run(scene_);
  for (int i = 0; i < frames; ++i) {
    if (i > 0) run.Step(dt_, options_.pool);
    Record(run, i, &rec);
    const RecordedFrame frame{i, run.time(), &run, &rec};
    for (const std::unique_ptr<RecordingSink>& sink : sinks_) sink->Frame(frame);
  }
  rec.events = run.events();
  written_.clear();
  for (const std::unique_ptr<RecordingSink>& sink : sinks_) written_.push_back(sink->Finish(rec));
  return rec;
}

SceneRecording RunScene(std::shared_ptr<const Scene> scene, ThreadPool* pool) {
  RecorderOptions options;
  options.pool = pool;
  SceneRecorder recorder(std::move(scene), options);
  return recorder.Run();
}

}  // namespace reach
