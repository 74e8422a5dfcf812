#include "render/video.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io.h"
#include "render/gl_context.h"

namespace fieldcov::render {

namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// Writes to the pipe with SIGPIPE blocked, so a dead ffmpeg is an error, not a killed process.
bool write_all(std::FILE* pipe, const void* data, std::size_t size) {
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  const bool ok = std::fwrite(data, 1, size, pipe) == size;
  if (!ok) {
    // Consume the pending SIGPIPE before unblocking.
    const timespec zero{0, 0};
    sigtimedwait(&block, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

}  // namespace

bool have_command(const std::string& command) {
  if (command.find('/') != std::string::npos) return ::access(command.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string p = (dir.empty() ? "." : dir) + "/" + command;
    if (::access(p.c_str(), X_OK) == 0 && !std::filesystem::is_directory(p)) return true;
  }
  return false;
}

VideoWriter::VideoWriter(const std::string& path, const VideoConfig& config)
    : m_path(path), m_config(config) {
  if (config.width <= 0 || config.height <= 0 || config.width % 2 || config.height % 2) {
    throw RenderError("video: size " + std::to_string(config.width) + "x" +
                      std::to_string(config.height) +
                      " must be positive and even (H.264 with yuv420p)");
  }
  if (!(config.fps > 0 && config.fps <= 1000)) {
    throw RenderError("video: fps must be in (0, 1000], got " + std::to_string(config.fps));
  }
  if (!have_command(config.ffmpeg)) {
    throw RenderError("video: the '" + config.ffmpeg +
                      "' command was not found (install Debian's ffmpeg: scripts/setup.sh)");
  }
  const std::filesystem::path target(path);
  if (target.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(target.parent_path(), ec);
  }
  // Names no other writer uses (two recordings of one file never share a temporary file);
  // the folder's next run removes them if this one is killed (core/run_dir.h).
  m_tmp = core::temporary_path_for(path);
  m_log = core::temporary_path_for(path + ".ffmpeg.log");
  char fps[32];
  std::snprintf(fps, sizeof(fps), "%.6g", config.fps);
  const std::string cmd =
      shell_quote(config.ffmpeg) +
      " -hide_banner -nostdin -loglevel error -y -f rawvideo -pix_fmt rgba -s " +
      std::to_string(config.width) + "x" + std::to_string(config.height) + " -r " + fps +
      " -i - -an -c:v libx264 -preset " + config.preset + " -crf " + std::to_string(config.crf) +
      " -pix_fmt yuv420p -movflags +faststart -f mp4 " + shell_quote(m_tmp) + " 2>" +
      shell_quote(m_log);
  m_pipe = ::popen(cmd.c_str(), "w");
  if (!m_pipe)
    throw RenderError("video: cannot start ffmpeg: " + std::string(std::strerror(errno)));
}

VideoWriter::~VideoWriter() {
  if (m_pipe) {
    ::pclose(m_pipe);
    std::error_code ec;
    std::filesystem::remove(m_tmp, ec);
    std::filesystem::remove(m_log, ec);
  }
}

void VideoWriter::write(const Image& frame) {
  if (!m_pipe) throw RenderError("video: write after close");
  if (frame.width != m_config.width || frame.height != m_config.height) {
    throw RenderError("video: frame of " + std::to_string(frame.width) + "x" +
                      std::to_string(frame.height) + " in a " + std::to_string(m_config.width) +
                      "x" + std::to_string(m_config.height) + " video");
  }
  if (!write_all(m_pipe, frame.rgba.data(), frame.rgba.size())) {
    ::pclose(m_pipe);
    m_pipe = nullptr;
    const std::string why = last_line(m_log);
    std::error_code ec;
    std::filesystem::remove(m_tmp, ec);
    std::filesystem::remove(m_log, ec);
    throw RenderError("video: ffmpeg stopped reading frames for " + m_path +
                      (why.empty() ? "" : ": " + why));
  }
  ++m_frames;
}

void VideoWriter::close() {
  if (!m_pipe) return;
  const int status = ::pclose(m_pipe);
  m_pipe = nullptr;
  const std::string why = last_line(m_log);
  std::error_code ec;
  std::filesystem::remove(m_log, ec);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(m_tmp, ec);
    throw RenderError("video: ffmpeg failed writing " + m_path + (why.empty() ? "" : ": " + why));
  }
  std::filesystem::rename(m_tmp, m_path, ec);
  if (ec)
    throw RenderError("video: cannot rename " + m_tmp + " to " + m_path + ": " + ec.message());
  core::file_written(m_path);
}

}  // namespace fieldcov::render
