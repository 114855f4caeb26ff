#include "reach/render/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace reach {
namespace {

// Everything a function prints to a FILE*.
class Captured {
 public:
  Captured() : file_(open_memstream(&buffer_, &size_)) {}
  ~Captured() {
    if (file_) std::fclose(file_);
    std::free(buffer_);
  }
  std::FILE* file() { return file_; }
  std::string text() {
    std::fflush(file_);
    return std::string(buffer_, size_);
  }

 private:
  char* buffer_ = nullptr;
  size_t size_ = 0;
  std::FILE* file_;
};

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(ProgressBar, FallsBackToPlainLinesOffATerminal) {
  Captured out;
  ProgressBar bar(100, out.file());  // a memory stream is not a terminal
  EXPECT_FALSE(bar.terminal());
  for (int done = 1; done <= 100; ++done) bar.Update(done, 0.1 * done);
  bar.Finish(10.0);
  const std::vector<std::string> lines = Lines(out.text());
  ASSERT_EQ(lines.size(), 11u) << out.text();  // each tenth once, then the summary
  EXPECT_EQ(lines[0], "render  10/100 frames  10%  10.0 frames/s  ETA 9.0 s");
  EXPECT_EQ(lines[4], "render  50/100 frames  50%  10.0 frames/s  ETA 5.0 s");
  EXPECT_EQ(lines[9], "render  100/100 frames  100%  10.0 frames/s  ETA 0.0 s");
  EXPECT_EQ(lines[10], "render: 100 frames in 10 s, 10.0 frames/s");
  EXPECT_EQ(out.text().find('\r'), std::string::npos);
  EXPECT_EQ(out.text().find('\x1b'), std::string::npos);
}

TEST(ProgressBar, PlainModeReportsAJumpOnce) {
  Captured out;
  ProgressOptions options;
  options.label = "gif";
  ProgressBar bar(8, out.file(), options);
  bar.Update(0, 0.0);
  bar.Update(8, 2.0);
  bar.Update(8, 3.0);
  bar.Finish(4.0);
  bar.Finish(5.0);
  const std::vector<std::string> lines = Lines(out.text());
  ASSERT_EQ(lines.size(), 2u) << out.text();
  EXPECT_EQ(lines[0], "gif  8/8 frames  100%  4.0 frames/s  ETA 0.0 s");
  EXPECT_EQ(lines[1], "gif: 8 frames in 4.0 s, 2.0 frames/s");
}

TEST(ProgressBar, TerminalModeRedrawsOneLine) {
  Captured out;
  ProgressOptions options;
  options.mode = ProgressOptions::Mode::kTerminal;
  options.width = 100;
  ProgressBar bar(40, out.file(), options);
  EXPECT_TRUE(bar.terminal());
  for (int done = 1; done <= 40; ++done) bar.Update(done, 0.05 * done);
  const std::string drawn = out.text();
  EXPECT_EQ(drawn.find('\n'), std::string::npos);
  // Redrawn at most every 0.1 s plus the last frame: 20 + 1 lines at most.
  long redraws = 0;
  for (char c : drawn) redraws += c == '\r';
  EXPECT_GE(redraws, 10);
  EXPECT_LE(redraws, 21);
  const size_t last = drawn.rfind('\r');
  const std::string line = drawn.substr(last + 1);
  EXPECT_EQ(line.rfind("render [#", 0), 0u) << line;
  EXPECT_NE(line.find("#]  40/40 frames  100%  20.0 frames/s  ETA 0.0 s"), std::string::npos) << line;
  EXPECT_EQ(line.find('-'), std::string::npos) << line;
  EXPECT_LE(static_cast<int>(line.size()), 100 + 3) << line;  // + the erase-line escape
  bar.Finish(2.0);
  EXPECT_EQ(out.text().back(), '\n');
}

TEST(ProgressBar, FormatsDurations) {
  EXPECT_EQ(ProgressBar::FormatDuration(0.44), "0.4 s");
  EXPECT_EQ(ProgressBar::FormatDuration(12.7), "12 s");
  EXPECT_EQ(ProgressBar::FormatDuration(65), "1:05");
  EXPECT_EQ(ProgressBar::FormatDuration(3723), "1:02:03");
  EXPECT_EQ(ProgressBar::FormatDuration(-1), "?");
  EXPECT_EQ(ProgressBar::FormatLine("x", "ticks", 0, 10, 0, 4), "x [----]  0/10 ticks  0%  -- ticks/s  ETA ?");
}

}  // namespace
}  // namespace reach
