// What the file sinks of recorder.h share: where they write, the label
// their messages carry, the directory of a scene's <output> name made
// before the run, and one path per character.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "reach/scene/recorder.h"

namespace reach::sink {

class FileSink : public RecordingSink {
 public:
  explicit FileSink(SinkTarget target) : target_(std::move(target)) {}

  // Makes the directory of an <output> name (its own files need none).
  void Begin(const Scene& scene, int frames) override;

 protected:
  // "<output bvh="motion.bvh">: " for a scene's name, "" for the output
  // directory's files.
  std::string Label() const;
  // `target.path` for character c of `count` (CharacterPath).
  std::string PathOf(const std::string& name, int count) const;
  // How Finish reports a file it wrote.
  std::string Shown(const std::string& path) const;
  // Runs `write`, prefixing what it throws with Label().
  template <typename Write>
  void Labelled(Write&& write) const {
    try {
      write();
    } catch (const std::exception& e) {
      throw std::runtime_error(Label() + e.what());
    }
  }

  const SinkTarget target_;
};

}  // namespace reach::sink
