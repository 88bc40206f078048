#include "gaitkit/util/number_format.h"
#include "gaitkit/video/piped_video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "gaitkit/util/error.h"

extern char** environ;

namespace gaitkit {
namespace {

// The first executable `name` on PATH, or "" when there is none.
std::string FindProgram(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

std::string FormatFps(double fps) { return FormatSignificant(fps, 6); }

}  // namespace

PipedVideoWriter::PipedVideoWriter(const std::filesystem::path& out, cv::Size size, double fps,
                                   const VideoEncoderOptions& options)
    : out_(out), size_(size), capacity_(static_cast<std::size_t>(std::max(1, options.queue_frames))) {
  Check(size.width > 0 && size.height > 0 && size.width % 2 == 0 && size.height % 2 == 0,
        out.string() + ": the frame size must be even for H.264, got " +
            std::to_string(size.width) + "x" + std::to_string(size.height));
  if (!(fps > 0)) fps = 30.0;
  const std::string ffmpeg = FindProgram("ffmpeg");
  Check(!ffmpeg.empty(), out.string() + ": no ffmpeg program on PATH to encode it; install "
                                       "ffmpeg (the Debian package ffmpeg)");
  // The encoder's messages go to a temporary file (a pipe nobody reads could fill and stall
  // it); on failure its tail is the error message.
  std::string log = (std::filesystem::temp_directory_path() / "gaitkit-ffmpeg-XXXXXX").string();
  const int log_fd = mkstemp(log.data());
  Check(log_fd >= 0, out.string() + ": cannot create a temporary file for the encoder's log");
  log_ = log;
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    close(log_fd);
    throw Error(out.string() + ": cannot open a pipe to ffmpeg: " + std::strerror(errno));
  }
  fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);  // fewer wake-ups per 2.7 MB frame; best effort
  i420_ = options.convert_to_i420;
  const std::vector<std::string> args = {ffmpeg, "-hide_banner", "-loglevel", "error",
                                         "-nostats", "-y", "-f", "rawvideo", "-pix_fmt",
                                         i420_ ? "yuv420p" : "bgr24", "-video_size",
                                         std::to_string(size.width) + "x" +
                                             std::to_string(size.height),
                                         "-framerate", FormatFps(fps), "-i", "pipe:0", "-an",
                                         "-c:v", "libx264", "-preset", options.preset, "-crf",
                                         std::to_string(options.crf), "-pix_fmt", "yuv420p",
                                         "-f", "mp4", out.string()};
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  close(log_fd);
  if (rc != 0) {
    close(fds[1]);
    std::filesystem::remove(log_);
    throw Error(out.string() + ": cannot start " + ffmpeg + ": " + std::strerror(rc));
  }
  pid_ = pid, pipe_fd_ = fds[1];
  encoder_ = "ffmpeg libx264 " + options.preset;
  thread_ = std::thread(&PipedVideoWriter::Feed, this);
}

PipedVideoWriter::~PipedVideoWriter() {
  if (!closed_) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closing_ = true, failed_ = true;  // abandon the frames still queued
      queue_.clear();
    }
    changed_.notify_all();
    thread_.join();
    if (pipe_fd_ >= 0) close(pipe_fd_);
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  if (!log_.empty()) {
    std::error_code ec;
    std::filesystem::remove(log_, ec);
  }
}

bool PipedVideoWriter::WriteAll(const unsigned char* data, std::size_t bytes) {
  while (bytes > 0) {
    const ssize_t n = write(pipe_fd_, data, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;  // EPIPE: the encoder has exited
    data += n, bytes -= static_cast<std::size_t>(n);
  }
  return true;
}

void PipedVideoWriter::Feed() {
  // A write to an encoder that died raises SIGPIPE, which would end the whole program: this
  // thread blocks it and sees EPIPE instead (the pending signal dies with the thread).
  sigset_t pipe_signal;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, nullptr);
  cv::Mat i420;  // reused: the pipe write has copied it before the next conversion
  for (;;) {
    cv::Mat frame;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();
    bool ok = true;
    if (i420_) {
      cv::cvtColor(frame, i420, cv::COLOR_BGR2YUV_I420);  // one (w, h * 3 / 2) plane set
      ok = WriteAll(i420.data, i420.total() * i420.elemSize());
    } else {
      ok = WriteAll(frame.data, frame.total() * frame.elemSize());
    }
    if (!ok) {
      std::lock_guard<std::mutex> lock(mutex_);
      failed_ = true;
      queue_.clear();
      changed_.notify_all();
      return;
    }
  }
}

std::string PipedVideoWriter::FailureMessage() {
  std::string message = out_.string() + ": the video encoder (" + encoder_ + ") failed";
  if (!log_.empty()) {
    std::ifstream in(log_);
    std::stringstream text;
    text << in.rdbuf();
    std::string log = text.str();
    while (!log.empty() && (log.back() == '\n' || log.back() == '\r')) log.pop_back();
    if (log.size() > 400) log = "..." + log.substr(log.size() - 400);
    if (!log.empty()) message += ": " + log;
  }
  return message;
}

void PipedVideoWriter::Write(const cv::Mat& bgr) {
  Check(bgr.type() == CV_8UC3 && bgr.size() == size_,
        out_.string() + ": a frame of the wrong size or type for the encoder");
  cv::Mat frame = bgr.isContinuous() ? bgr : bgr.clone();
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return failed_ || queue_.size() < capacity_; });
  if (failed_) {
    lock.unlock();
    Close();  // reaps the encoder and throws with its message
    throw Error(FailureMessage());
  }
  queue_.push_back(std::move(frame));
  changed_.notify_all();
}

void PipedVideoWriter::Close() {
  if (closed_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  thread_.join();
  closed_ = true;
  close(pipe_fd_);
  pipe_fd_ = -1;
  int status = 0;
  pid_t waited;
  do {
    waited = waitpid(pid_, &status, 0);
  } while (waited < 0 && errno == EINTR);
  pid_ = -1;
  if (failed_ || waited < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error(FailureMessage());
}

}  // namespace gaitkit
