// MP4 and GIF through ffmpeg, fed raw RGB frames through a pipe (no PNG
// round trip): ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - ...
// ffmpeg is optional: FindExecutable("ffmpeg") says whether it is there.
#pragma once

#include <cstdint>
#include <string>

#include "reach/render/image.h"

namespace reach {

enum class VideoFormat : uint8_t { kMp4, kGif };
const char* ToString(VideoFormat format);  // "mp4", "gif"
// From the path's extension: .mp4 .m4v .mov -> kMp4, .gif -> kGif (any
// case); false (format untouched) for others.
bool VideoFormatFromPath(const std::string& path, VideoFormat* format);

// The path of executable `name` as execvp would find it on $PATH (a name
// with a '/' is taken as a path), empty when there is none.
std::string FindExecutable(const std::string& name);

struct VideoOptions {
  double fps = 30;                       // input frames per second, > 0
  VideoFormat format = VideoFormat::kMp4;
  int crf = 20;                          // MP4 quality: x264 CRF, 0 (lossless) .. 51
  int gif_width = 0;                     // GIF: scaled to this width, px (0: the frame width)
  double gif_fps = 0;                    // GIF: frames per second kept (0: all)
  std::string ffmpeg;                    // ffmpeg's path; empty: FindExecutable("ffmpeg")
};

class VideoWriter {
 public:
  // Starts ffmpeg encoding width x height frames into `path` (overwritten).
  // MP4 uses libx264 (yuv420p, odd sizes padded to even) when this ffmpeg
  // has it, else MPEG-4 part 2; GIF uses one palettegen/paletteuse graph.
  // Throws RenderError when ffmpeg is not found (saying what to install),
  // cannot be started, or the arguments are invalid.
  VideoWriter(const std::string& path, int width, int height, const VideoOptions& options = {});
  // Close()s a writer still open, ignoring its result.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Sends one frame. False (and nothing sent) for a frame of another size
  // or after ffmpeg stopped; error() says why.
  bool Write(const Image& frame);
  // Ends the stream and waits for ffmpeg. False when ffmpeg failed or wrote
  // nothing; error() then holds the end of its messages.
  bool Close();

  bool is_open() const { return pid_ > 0; }
  int frames() const { return frames_; }
  const std::string& path() const { return path_; }
  const std::string& error() const { return error_; }

 private:
  bool Finish();

  std::string path_;
  int width_ = 0, height_ = 0, frames_ = 0;
  int pid_ = -1;      // ffmpeg
  int pipe_fd_ = -1;  // its stdin
  int log_fd_ = -1;   // its stderr (an unlinked temporary file)
  bool failed_ = false;
  std::string error_;
};

}  // namespace reach
