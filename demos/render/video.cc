#include "reach/render/video.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "reach/render/renderer.h"

extern char** environ;

namespace reach {
namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool EndsWith(const std::string& s, const char* suffix) {
  const size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

bool IsExecutableFile(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

// A temporary file already unlinked: ffmpeg's stderr, read back on failure.
int OpenLogFile() {
  const char* dir = std::getenv("TMPDIR");
  std::string pattern = std::string(dir && *dir ? dir : "/tmp") + "/reach_ffmpeg_XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd >= 0) ::unlink(name.data());
  return fd;
}

std::string ReadTail(int fd, size_t max_bytes) {
  if (fd < 0) return {};
  const off_t end = ::lseek(fd, 0, SEEK_END);
  if (end <= 0) return {};
  const off_t start = end > static_cast<off_t>(max_bytes) ? end - static_cast<off_t>(max_bytes) : 0;
  std::string text(static_cast<size_t>(end - start), '\0');
  const ssize_t n = ::pread(fd, text.data(), text.size(), start);
  text.resize(n > 0 ? static_cast<size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

// Starts argv[0] with stdin, stdout and stderr on the given descriptors.
// Returns the pid, or -1 with errno set.
pid_t Spawn(const std::vector<std::string>& args, int in_fd, int out_fd, int err_fd) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (in_fd >= 0) {
    posix_spawn_file_actions_adddup2(&actions, in_fd, 0);
  } else {
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  }
  if (out_fd >= 0) {
    posix_spawn_file_actions_adddup2(&actions, out_fd, 1);
  } else {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  }
  if (err_fd >= 0) {
    posix_spawn_file_actions_adddup2(&actions, err_fd, 2);
  } else {
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    errno = rc;
    return -1;
  }
  return pid;
}

int WaitExit(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// True when `ffmpeg -encoders` lists `encoder`.
bool HasEncoder(const std::string& ffmpeg, const char* encoder) {
  const int log = OpenLogFile();
  if (log < 0) return false;
  const pid_t pid = Spawn({ffmpeg, "-hide_banner", "-encoders"}, -1, log, -1);
  bool found = false;
  if (pid > 0 && WaitExit(pid) == 0) {
    const std::string list = ReadTail(log, 1 << 20);
    found = list.find(std::string(" ") + encoder + " ") != std::string::npos;
  }
  ::close(log);
  return found;
}

// Writes everything, with SIGPIPE blocked on this thread so that a dead
// ffmpeg gives EPIPE instead of killing the process.
bool WriteAll(int fd, const uint8_t* data, size_t size, int* error) {
  sigset_t block, old, pending;
  sigemptyset(&block);
  sigaddset(&block, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  sigpending(&pending);
  const bool was_pending = sigismember(&pending, SIGPIPE) == 1;
  bool ok = true;
  *error = 0;
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      *error = errno;
      ok = false;
      break;
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  if (!ok && *error == EPIPE && !was_pending) {
    const timespec zero = {0, 0};
    sigtimedwait(&block, nullptr, &zero);  // consume our SIGPIPE before unblocking
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

}  // namespace

const char* ToString(VideoFormat format) {
  return format == VideoFormat::kGif ? "gif" : "mp4";
}

bool VideoFormatFromPath(const std::string& path, VideoFormat* format) {
  const std::string lower = Lower(path);
  if (EndsWith(lower, ".mp4") || EndsWith(lower, ".m4v") || EndsWith(lower, ".mov")) {
    *format = VideoFormat::kMp4;
    return true;
  }
  if (EndsWith(lower, ".gif")) {
    *format = VideoFormat::kGif;
    return true;
  }
  return false;
}

std::string FindExecutable(const std::string& name) {
  if (name.empty()) return {};
  if (name.find('/') != std::string::npos) return IsExecutableFile(name) ? name : std::string();
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + name;
    if (IsExecutableFile(candidate)) return candidate;
    start = end + 1;
  }
  return {};
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, const VideoOptions& options)
    : path_(path), width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw RenderError(path + ": video frames must have a positive size, not " +
                      std::to_string(width) + "x" + std::to_string(height));
  }
  if (!std::isfinite(options.fps) || !(options.fps > 0)) {
    throw RenderError(path + ": video fps must be positive");
  }
  const std::string ffmpeg = options.ffmpeg.empty() ? FindExecutable("ffmpeg") : options.ffmpeg;
  if (ffmpeg.empty() || !IsExecutableFile(ffmpeg)) {
    throw RenderError(path + ": writing " + ToString(options.format) + " needs ffmpeg" +
                      (options.ffmpeg.empty() ? " on PATH" : " at " + options.ffmpeg) +
                      " (apt-get install ffmpeg); PNG frames need nothing");
  }
  std::vector<std::string> args = {ffmpeg, "-hide_banner", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgb24",
                                   "-s", std::to_string(width) + "x" + std::to_string(height),
                                   "-r", Number(options.fps), "-i", "-", "-an"};
  if (options.format == VideoFormat::kMp4) {
    if (width % 2 != 0 || height % 2 != 0) {
      args.insert(args.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"});
    }
    if (HasEncoder(ffmpeg, "libx264")) {
      const int crf = std::clamp(options.crf, 0, 51);
      args.insert(args.end(), {"-c:v", "libx264", "-preset", "veryfast", "-crf", std::to_string(crf),
                               "-pix_fmt", "yuv420p"});
    } else {
      args.insert(args.end(), {"-c:v", "mpeg4", "-q:v", "3", "-pix_fmt", "yuv420p"});
    }
    args.insert(args.end(), {"-movflags", "+faststart", "-f", "mp4"});
  } else {
    std::string graph;
    if (options.gif_fps > 0 && std::isfinite(options.gif_fps)) graph += "fps=" + Number(options.gif_fps) + ",";
    if (options.gif_width > 0) graph += "scale=" + std::to_string(options.gif_width) + ":-1:flags=lanczos,";
    graph += "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer:bayer_scale=4:diff_mode=rectangle";
    args.insert(args.end(), {"-filter_complex", graph, "-loop", "0", "-f", "gif"});
  }
  args.push_back(path);

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw RenderError(path + ": cannot create a pipe to ffmpeg: " + std::strerror(errno));
  }
  log_fd_ = OpenLogFile();
  const pid_t pid = Spawn(args, fds[0], -1, log_fd_);
  const int spawn_errno = errno;
  ::close(fds[0]);
  if (pid < 0) {
    ::close(fds[1]);
    if (log_fd_ >= 0) ::close(log_fd_);
    log_fd_ = -1;
    throw RenderError(path + ": cannot start " + ffmpeg + ": " + std::strerror(spawn_errno));
  }
  pid_ = pid;
  pipe_fd_ = fds[1];
}

VideoWriter::~VideoWriter() {
  if (is_open()) Close();
  if (log_fd_ >= 0) ::close(log_fd_);
}

bool VideoWriter::Write(const Image& frame) {
  if (!is_open() || failed_) {
    if (error_.empty()) error_ = path_ + ": the video is closed";
    return false;
  }
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgb.size() != static_cast<size_t>(width_) * height_ * 3) {
    error_ = path_ + ": frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
             ", the video " + std::to_string(width_) + "x" + std::to_string(height_);
    return false;
  }
  int error = 0;
  if (!WriteAll(pipe_fd_, frame.rgb.data(), frame.rgb.size(), &error)) {
    failed_ = true;
    Finish();
    if (error_.empty()) error_ = path_ + ": writing to ffmpeg failed: " + std::strerror(error);
    return false;
  }
  ++frames_;
  return true;
}

bool VideoWriter::Close() {
  if (!is_open()) return !failed_ && error_.empty();
  return Finish();
}

bool VideoWriter::Finish() {
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  const int code = WaitExit(pid_);
  pid_ = -1;
  if (code != 0) {
    failed_ = true;
    const std::string tail = ReadTail(log_fd_, 2000);
    error_ = path_ + ": ffmpeg exited with status " + std::to_string(code) +
             (tail.empty() ? std::string() : ": " + tail);
    return false;
  }
  struct stat st;
  if (::stat(path_.c_str(), &st) != 0 || st.st_size == 0) {
    failed_ = true;
    error_ = path_ + ": ffmpeg wrote no file";
    return false;
  }
  return !failed_;
}

}  // namespace reach
