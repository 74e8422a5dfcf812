#pragma once
// MP4 video by piping raw RGBA frames to the `ffmpeg` command (H.264, yuv420p).
#include <cstdio>
#include <string>

#include "render/image.h"

namespace fieldcov::render {

/// Video settings.
struct VideoConfig {
  int width = 640;                   ///< pixels, even
  int height = 640;                  ///< pixels, even
  double fps = 10.0;                 ///< frames per second
  int crf = 20;                      ///< x264 quality (lower is better)
  std::string preset = "superfast";  ///< x264 speed preset (flat graphics compress well anyway)
  std::string ffmpeg = "ffmpeg";     ///< command name or path
};

/// Writes frames to an MP4 file. The file appears (atomically, by rename) on close().
class VideoWriter {
 public:
  /// Starts ffmpeg; throws RenderError when it is missing or the size is odd or zero.
  VideoWriter(const std::string& path, const VideoConfig& config);
  /// Abandons an unfinished video (the partial file is removed).
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends one frame of the configured size; throws RenderError when ffmpeg has failed.
  void write(const Image& frame);
  /// Finishes the file; throws RenderError (with ffmpeg's last message) when encoding failed.
  void close();
  /// Frames written so far.
  int frames() const { return m_frames; }

 private:
  std::string m_path, m_tmp, m_log;
  VideoConfig m_config;
  std::FILE* m_pipe = nullptr;
  int m_frames = 0;
};

/// True when `command` (a name looked up in PATH, or a path) is an executable file.
bool have_command(const std::string& command);

}  // namespace fieldcov::render
