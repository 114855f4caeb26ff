#include "reach/render/progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace reach {
namespace {

int TerminalWidth(std::FILE* stream) {
  winsize size{};
  if (::ioctl(fileno(stream), TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
  if (const char* columns = std::getenv("COLUMNS")) {
    const int n = std::atoi(columns);
    if (n > 0) return n;
  }
  return 80;
}

std::string Fixed(double value, int decimals) {
  char buffer[48];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

}  // namespace

ProgressBar::ProgressBar(int total, std::FILE* stream, const ProgressOptions& options)
    : total_(std::max(total, 1)),
      stream_(stream),
      options_(options),
      start_(std::chrono::steady_clock::now()) {
  switch (options.mode) {
    case ProgressOptions::Mode::kTerminal: terminal_ = true; break;
    case ProgressOptions::Mode::kPlain: terminal_ = false; break;
    case ProgressOptions::Mode::kAuto: terminal_ = stream != nullptr && ::isatty(fileno(stream)) == 1; break;
  }
  width_ = options.width > 0 ? options.width : (terminal_ ? TerminalWidth(stream) : 80);
}

std::string ProgressBar::FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  if (seconds < 10) return Fixed(seconds, 1) + " s";
  if (seconds < 60) return Fixed(std::floor(seconds), 0) + " s";
  const long total = static_cast<long>(std::lround(seconds));
  char buffer[32];
  if (total < 3600) {
    std::snprintf(buffer, sizeof(buffer), "%ld:%02ld", total / 60, total % 60);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60, total % 60);
  }
  return buffer;
}

std::string ProgressBar::FormatLine(const std::string& label, const std::string& unit, int done,
                                    int total, double elapsed_seconds, int bar_width) {
  total = std::max(total, 1);
  done = std::clamp(done, 0, total);
  std::string line = label;
  if (bar_width > 0) {
    const int filled = static_cast<int>(static_cast<long>(bar_width) * done / total);
    line += " [" + std::string(static_cast<size_t>(filled), '#') +
            std::string(static_cast<size_t>(bar_width - filled), '-') + "]";
  }
  line += "  " + std::to_string(done) + "/" + std::to_string(total) + " " + unit;
  line += "  " + std::to_string(static_cast<int>(100L * done / total)) + "%";
  if (elapsed_seconds > 0 && done > 0) {
    const double rate = done / elapsed_seconds;
    line += "  " + Fixed(rate, 1) + " " + unit + "/s";
    line += "  ETA " + FormatDuration((total - done) / rate);
  } else {
    line += "  -- " + unit + "/s  ETA ?";
  }
  return line;
}

void ProgressBar::Update(int done) {
  Update(done, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
}

void ProgressBar::Update(int done, double elapsed_seconds) {
  if (finished_ || stream_ == nullptr) return;
  done = std::clamp(done, 0, total_);
  const int previous = last_done_;
  last_done_ = done;
  if (terminal_) {
    // Redraw at a bounded rate, but always show the last unit.
    if (done == previous) return;
    if (done != total_ && elapsed_seconds - last_draw_ < options_.min_redraw_seconds) return;
    last_draw_ = elapsed_seconds;
    Print(done, elapsed_seconds, false);
  } else {
    const int step = static_cast<int>(10L * done / total_);
    if (step < next_plain_step_) return;
    next_plain_step_ = step + 1;
    Print(done, elapsed_seconds, false);
  }
}

void ProgressBar::Print(int done, double elapsed, bool final_line) {
  if (final_line) {
    std::string line = options_.label + ": " + std::to_string(done) + " " + options_.unit + " in " +
                       FormatDuration(elapsed);
    if (elapsed > 0 && done > 0) line += ", " + Fixed(done / elapsed, 1) + " " + options_.unit + "/s";
    if (terminal_) {
      std::fprintf(stream_, "\r%s\x1b[K\n", line.c_str());
    } else {
      std::fprintf(stream_, "%s\n", line.c_str());
    }
    std::fflush(stream_);
    return;
  }
  if (!terminal_) {
    std::fprintf(stream_, "%s\n", FormatLine(options_.label, options_.unit, done, total_, elapsed, 0).c_str());
    std::fflush(stream_);
    return;
  }
  const int bare = static_cast<int>(FormatLine(options_.label, options_.unit, done, total_, elapsed, 0).size());
  const int bar = std::clamp(width_ - bare - 4, 0, 50);
  const std::string line = FormatLine(options_.label, options_.unit, done, total_, elapsed, bar >= 10 ? bar : 0);
  std::fprintf(stream_, "\r%s\x1b[K", line.c_str());
  std::fflush(stream_);
}

void ProgressBar::Finish() {
  Finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
}

void ProgressBar::Finish(double elapsed_seconds) {
  if (finished_ || stream_ == nullptr) return;
  finished_ = true;
  Print(last_done_ < 0 ? 0 : last_done_, elapsed_seconds, true);
}

}  // namespace reach
