#include "render/video_encoder.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string_view>
#include <system_error>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/error.hpp"

extern char** environ;

namespace etank::render {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

bool is_executable_file(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error) && ::access(path.c_str(), X_OK) == 0;
}

std::string format_fps(double fps) { return fmt::format("{:.6g}", fps); }

// The arguments after `ffmpeg`: raw frames in on standard input, the encoded clip out to `output`.
std::vector<std::string> ffmpeg_arguments(VideoFormat format, const VideoSettings& settings,
                                          const fs::path& output) {
  std::vector<std::string> args = {"-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgb24",
                                   "-video_size", fmt::format("{}x{}", settings.size.width, settings.size.height),
                                   "-framerate", format_fps(settings.fps), "-i", "pipe:0",
                                   "-filter_threads", "1", "-map_metadata", "-1", "-fflags", "+bitexact"};
  if (format == VideoFormat::mp4) {
    // One encoder thread: the machine's cores belong to the simulations, and one thread encodes the same frames
    // to the same bytes.
    args.insert(args.end(), {"-c:v", "libx264", "-preset", "veryfast", "-threads", "1", "-pix_fmt", "yuv420p",
                             "-movflags", "+faststart", "-f", "mp4"});
  } else {
    // A palette made from the clip itself (two passes over the frames inside one filter graph).
    args.insert(args.end(), {"-filter_complex",
                             "split[frames][for_palette];[for_palette]palettegen=stats_mode=diff[palette];"
                             "[frames][palette]paletteuse=dither=bayer:bayer_scale=3",
                             "-loop", "0", "-f", "gif"});
  }
  args.push_back(output.string());
  return args;
}

void send_all(int socket, const std::uint8_t* bytes, std::size_t size, const std::function<void()>& on_closed) {
  while (size > 0) {
    const ssize_t sent = ::send(socket, bytes, size, MSG_NOSIGNAL);  // no SIGPIPE if ffmpeg has gone
    if (sent < 0) {
      if (errno == EINTR) continue;
      on_closed();
      return;
    }
    bytes += sent;
    size -= static_cast<std::size_t>(sent);
  }
}

}  // namespace

VideoFormat video_format_of(const fs::path& path) {
  const std::string extension = lower(path.extension().string());
  if (extension == ".mp4") return VideoFormat::mp4;
  if (extension == ".gif") return VideoFormat::gif;
  throw UserError(fmt::format("video '{}': unknown extension '{}', use .mp4 (H.264) or .gif", path.string(),
                              path.extension().string()));
}

fs::path find_ffmpeg() {
  const char* path_variable = std::getenv("PATH");
  std::string_view rest = path_variable != nullptr ? path_variable : "";
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    const std::string_view directory = rest.substr(0, colon);
    if (!directory.empty() && is_executable_file(fs::path(directory) / "ffmpeg"))
      return fs::path(directory) / "ffmpeg";
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  throw UserError("ffmpeg is not on PATH and videos are encoded by it: install it (apt-get install ffmpeg, or "
                  "run scripts/setup)");
}

VideoEncoder::VideoEncoder(fs::path destination, const VideoSettings& settings)
    : destination_(std::move(destination)), settings_(settings), format_(video_format_of(destination_)) {
  if (!(std::isfinite(settings_.fps) && settings_.fps > 0.0 && settings_.fps <= 1000.0))
    throw UserError(fmt::format("video frame rate {} is not in (0, 1000] frames per second", settings_.fps));
  if (format_ == VideoFormat::mp4 && (settings_.size.width % 2 != 0 || settings_.size.height % 2 != 0)) {
    throw UserError(fmt::format("video size {}x{}: H.264 (.mp4) needs an even width and height",
                                settings_.size.width, settings_.size.height));
  }
  const fs::path ffmpeg = find_ffmpeg();
  const fs::path directory = destination_.has_parent_path() ? destination_.parent_path() : fs::path(".");
  std::error_code error;
  if (!fs::is_directory(directory, error)) {
    throw UserError(fmt::format("cannot write video '{}': directory '{}' does not exist (create it or choose "
                                "another path)", destination_.string(), directory.string()));
  }
  if (fs::is_directory(destination_, error))
    throw UserError(fmt::format("cannot write video '{}': it is a directory", destination_.string()));
  if (fs::exists(destination_, error) && !settings_.overwrite) {
    throw UserError(fmt::format("video '{}' already exists: remove it, choose another path or pass --overwrite",
                                destination_.string()));
  }
  std::string temp_template = (directory / ("." + destination_.filename().string() + ".partial-XXXXXX")).string();
  const int temp_fd = ::mkstemp(temp_template.data());
  if (temp_fd < 0) {
    throw UserError(fmt::format("cannot write video '{}': {} (choose a writable directory)", destination_.string(),
                                std::strerror(errno)));
  }
  ::fchmod(temp_fd, 0644);  // mkstemp's 0600 would leave the video readable by its owner only
  ::close(temp_fd);
  temp_path_ = temp_template;
  try {
    start_ffmpeg(ffmpeg);
  } catch (...) {
    discard();
    throw;
  }
}

VideoEncoder::~VideoEncoder() {
  if (!committed_) discard();
}

void VideoEncoder::start_ffmpeg(const fs::path& ffmpeg) {
  ffmpeg_log_ = std::tmpfile();
  if (ffmpeg_log_ == nullptr) throw UserError(fmt::format("cannot create a temporary file: {}", std::strerror(errno)));
  ::fcntl(::fileno(ffmpeg_log_), F_SETFD, FD_CLOEXEC);
  int sockets[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0)
    throw UserError(fmt::format("cannot connect to ffmpeg: {}", std::strerror(errno)));
  frame_socket_ = sockets[0];

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sockets[1], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, ::fileno(ffmpeg_log_), STDERR_FILENO);
  std::vector<std::string> args = ffmpeg_arguments(format_, settings_, temp_path_);
  args.insert(args.begin(), ffmpeg.string());
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const int spawned = ::posix_spawn(&ffmpeg_pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(sockets[1]);
  if (spawned != 0) {
    ffmpeg_pid_ = -1;
    throw UserError(fmt::format("cannot start {}: {}", ffmpeg.string(), std::strerror(spawned)));
  }
}

void VideoEncoder::write_frame(std::span<const std::uint8_t> rgb) {
  assert(!closed_ && frame_socket_ >= 0);
  assert(rgb.size() == 3 * static_cast<std::size_t>(settings_.size.width) * settings_.size.height);
  send_all(frame_socket_, rgb.data(), rgb.size(), [this] {
    const int status = wait_for_ffmpeg();
    throw UserError(fmt::format("ffmpeg stopped while encoding '{}' (exit status {}): {}", destination_.string(),
                                status, ffmpeg_error_text()));
  });
  ++frames_written_;
}

void VideoEncoder::close() {
  assert(!closed_);
  ::close(frame_socket_);  // end of input: ffmpeg writes the file's end
  frame_socket_ = -1;
  const int status = wait_for_ffmpeg();
  if (status != 0) {
    throw UserError(fmt::format("ffmpeg failed to encode '{}' (exit status {}): {}", destination_.string(), status,
                                ffmpeg_error_text()));
  }
  io::sync_file(temp_path_);
  closed_ = true;
}

void VideoEncoder::commit() {
  assert(!committed_);
  if (!closed_) close();
  if (::rename(temp_path_.c_str(), destination_.c_str()) != 0) {
    throw UserError(fmt::format("cannot put video '{}' in place: {}", destination_.string(), std::strerror(errno)));
  }
  committed_ = true;
  io::sync_directory(destination_.has_parent_path() ? destination_.parent_path() : fs::path("."));
  std::fclose(ffmpeg_log_);
  ffmpeg_log_ = nullptr;
}

// ffmpeg's exit status (128 + signal if it was killed); −1 if it was never started.
int VideoEncoder::wait_for_ffmpeg() {
  if (ffmpeg_pid_ < 0) return -1;
  int status = 0;
  while (::waitpid(ffmpeg_pid_, &status, 0) < 0 && errno == EINTR) {
  }
  ffmpeg_pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The last line ffmpeg printed (its error), on one line.
std::string VideoEncoder::ffmpeg_error_text() {
  if (ffmpeg_log_ == nullptr) return "no message";
  std::string text;
  std::rewind(ffmpeg_log_);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, ffmpeg_log_)) > 0;) text.append(buffer, n);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  // ffmpeg names a file system's refusal ("Could not write header …: No space left on device") on a line of
  // its own before its summary ("Error initializing output stream"): that line is the cause.
  for (const int cause : {ENOSPC, EDQUOT, EFBIG, EIO, EROFS}) {
    const std::size_t at = text.find(std::strerror(cause));
    if (at == std::string::npos) continue;
    const std::size_t start = text.rfind('\n', at);
    const std::size_t end = text.find('\n', at);
    return text.substr(start == std::string::npos ? 0 : start + 1, end == std::string::npos ? std::string::npos : end - (start == std::string::npos ? 0 : start + 1));
  }
  const std::size_t last_line = text.rfind('\n');
  if (last_line != std::string::npos) text.erase(0, last_line + 1);
  return text.empty() ? "no message" : text;
}

void VideoEncoder::discard() {
  if (frame_socket_ >= 0) ::close(frame_socket_);
  frame_socket_ = -1;
  if (ffmpeg_pid_ > 0) {
    ::kill(ffmpeg_pid_, SIGKILL);
    wait_for_ffmpeg();
  }
  if (!temp_path_.empty()) {
    std::error_code ignored;
    fs::remove(temp_path_, ignored);
  }
  if (ffmpeg_log_ != nullptr) std::fclose(ffmpeg_log_);
  ffmpeg_log_ = nullptr;
}

}  // namespace etank::render
