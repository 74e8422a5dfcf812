#pragma once
// What ffprobe says of a video's first stream, for the video tests.
#include <cstdio>
#include <filesystem>
#include <string>

#include "support/cli.h"

namespace fieldcov::testing {

/// "codec,width,height,pix_fmt,frames" of the first video stream ("" when ffprobe fails).
inline std::string ffprobe_summary(const std::filesystem::path& file) {
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=width,height,nb_read_frames,pix_fmt,codec_name -of csv=p=0 " +
      quote(file.string());
  std::FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[256];
  while (p && std::fgets(buf, sizeof(buf), p)) out += buf;
  if (p) pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace fieldcov::testing
