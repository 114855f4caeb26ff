#include "reach/render/video.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <sys/stat.h>

#include "reach/render/renderer.h"
#include "render_test_util.h"

namespace reach {
namespace {

using test::TempPath;

std::string Head(const std::string& path, size_t n) {
  std::ifstream file(path, std::ios::binary);
  std::string bytes(n, '\0');
  file.read(bytes.data(), static_cast<std::streamsize>(n));
  bytes.resize(static_cast<size_t>(file.gcount()));
  return bytes;
}

long FileSize(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 ? static_cast<long>(st.st_size) : -1;
}

// A moving gradient, so the encoder has something to encode.
Image Frame(int w, int h, int t) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<uint8_t>(x * 4 + t * 8);
      p[1] = static_cast<uint8_t>(y * 4);
      p[2] = static_cast<uint8_t>(128 + t);
    }
  }
  return image;
}

#define REQUIRE_FFMPEG()                                                        \
  do {                                                                          \
    if (FindExecutable("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg is not installed"; \
  } while (false)

TEST(VideoWriter, PipesFramesIntoAnMp4) {
  REQUIRE_FFMPEG();
  for (const auto& [w, h] : {std::pair{64, 48}, std::pair{65, 49}}) {  // odd sizes are padded
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    const std::string path = TempPath(std::to_string(w) + ".mp4");
    VideoWriter video(path, w, h);
    for (int t = 0; t < 15; ++t) ASSERT_TRUE(video.Write(Frame(w, h, t))) << video.error();
    ASSERT_TRUE(video.Close()) << video.error();
    EXPECT_EQ(video.frames(), 15);
    EXPECT_GT(FileSize(path), 500);
    EXPECT_EQ(Head(path, 8).substr(4), "ftyp");  // an ISO media file
    std::remove(path.c_str());
  }
}

TEST(VideoWriter, PipesFramesIntoAGif) {
  REQUIRE_FFMPEG();
  const std::string path = TempPath("run.gif");
  VideoOptions options;
  options.format = VideoFormat::kGif;
  options.gif_width = 32;
  options.gif_fps = 10;
  VideoWriter video(path, 64, 48, options);
  for (int t = 0; t < 10; ++t) ASSERT_TRUE(video.Write(Frame(64, 48, t))) << video.error();
  ASSERT_TRUE(video.Close()) << video.error();
  EXPECT_EQ(Head(path, 6), "GIF89a");
  std::remove(path.c_str());
}

TEST(VideoWriter, RendererFramesGoStraightIn) {
  REQUIRE_FFMPEG();
  std::unique_ptr<Renderer> renderer = test::MakeRenderer(test::SmallOptions(160, 120));
  ASSERT_NE(renderer, nullptr);
  const std::string path = TempPath("render.mp4");
  VideoWriter video(path, renderer->width(), renderer->height());
  Image image;
  for (int t = 0; t < 10; ++t) {
    renderer->BeginFrame(Camera{});
    renderer->DrawSphere(Eigen::Vector3d(0.1 * t - 0.5, 1, 0), 0.2, Rgb(0xe02020));
    renderer->EndFrame(&image);
    ASSERT_TRUE(video.Write(image)) << video.error();
  }
  ASSERT_TRUE(video.Close()) << video.error();
  EXPECT_GT(FileSize(path), 500);
  std::remove(path.c_str());
}

TEST(VideoWriter, RefusesFramesOfAnotherSize) {
  REQUIRE_FFMPEG();
  const std::string path = TempPath("size.mp4");
  VideoWriter video(path, 64, 48);
  EXPECT_FALSE(video.Write(Frame(32, 48, 0)));
  EXPECT_NE(video.error().find("32x48"), std::string::npos) << video.error();
  EXPECT_TRUE(video.Write(Frame(64, 48, 0))) << video.error();
  EXPECT_TRUE(video.Close()) << video.error();
  std::remove(path.c_str());
}

// ffmpeg cannot open the output: the writer reports its message and the
// process survives the broken pipe.
TEST(VideoWriter, ReportsFfmpegFailures) {
  REQUIRE_FFMPEG();
  const std::string path = TempPath("no/such/dir/out.mp4");
  VideoWriter video(path, 64, 48);
  for (int t = 0; t < 60 && video.Write(Frame(64, 48, t)); ++t) {
  }
  EXPECT_FALSE(video.Close());
  EXPECT_NE(video.error().find("ffmpeg exited with status"), std::string::npos) << video.error();
  EXPECT_FALSE(video.Write(Frame(64, 48, 0)));
}

TEST(VideoWriter, SaysWhatToInstallWithoutFfmpeg) {
  VideoOptions options;
  options.ffmpeg = "/nonexistent/bin/ffmpeg";
  try {
    VideoWriter video(TempPath("none.mp4"), 64, 48, options);
    ADD_FAILURE() << "no throw";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("apt-get install ffmpeg"), std::string::npos) << e.what();
  }
  EXPECT_THROW(VideoWriter(TempPath("zero.mp4"), 0, 48), RenderError);
}

TEST(FindExecutable, LooksAlongPath) {
  EXPECT_FALSE(FindExecutable("sh").empty());
  EXPECT_TRUE(FindExecutable("reach-no-such-program-here").empty());
  EXPECT_EQ(FindExecutable("/bin/sh"), "/bin/sh");
  EXPECT_TRUE(FindExecutable("").empty());
}

TEST(VideoFormatFromPath, UsesTheExtension) {
  VideoFormat format = VideoFormat::kGif;
  EXPECT_TRUE(VideoFormatFromPath("out/run.MP4", &format));
  EXPECT_EQ(format, VideoFormat::kMp4);
  EXPECT_TRUE(VideoFormatFromPath("a.gif", &format));
  EXPECT_EQ(format, VideoFormat::kGif);
  EXPECT_FALSE(VideoFormatFromPath("a.png", &format));
  EXPECT_EQ(format, VideoFormat::kGif);
}

}  // namespace
}  // namespace reach
