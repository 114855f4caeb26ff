// A progress bar for long renders: frames done, frames per second and the
// time left. On a terminal it redraws one line in place; when the stream is
// not a terminal (a log file, CI, a pipe) it prints a plain line every
// tenth of the work instead, so logs stay readable.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace reach {

struct ProgressOptions {
  enum class Mode : uint8_t { kAuto, kTerminal, kPlain };
  std::string label = "render";   // first word of every line
  std::string unit = "frames";
  Mode mode = Mode::kAuto;        // kAuto: isatty(fileno(stream)) picks
  int width = 0;                  // terminal line width; 0: $COLUMNS or the terminal's, else 80
  double min_redraw_seconds = 0.1;  // terminal redraws at most this often
};

class ProgressBar {
 public:
  // `total` > 0 units of work; `stream` must outlive the bar.
  ProgressBar(int total, std::FILE* stream = stderr, const ProgressOptions& options = {});

  // `done` units finished, time measured from construction.
  void Update(int done);
  // The same with the elapsed time given (s since the start), for replays
  // and tests.
  void Update(int done, double elapsed_seconds);
  // The closing line ("render: 120 frames in 4.0 s, 30.0 frames/s"); a
  // second call does nothing.
  void Finish();
  void Finish(double elapsed_seconds);

  bool terminal() const { return terminal_; }

  // "0.4 s", "12 s", "1:05", "1:02:03".
  static std::string FormatDuration(double seconds);
  // The line Update would print for these figures, without "\r" and
  // padding: "render  42/120 frames  35%  30.1 frames/s  ETA 2.6 s", with the
  // bar between the label and the count when bar_width > 0.
  static std::string FormatLine(const std::string& label, const std::string& unit, int done,
                                int total, double elapsed_seconds, int bar_width);

 private:
  void Print(int done, double elapsed, bool final_line);

  int total_;
  std::FILE* stream_;
  ProgressOptions options_;
  bool terminal_ = false;
  bool finished_ = false;
  int width_ = 80;
  int last_done_ = -1;
  int next_plain_step_ = 1;  // next tenth to report in plain mode
  double last_draw_ = -1e9;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace reach
