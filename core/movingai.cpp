#include "core/movingai.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "core/io.h"
#include "core/toml_diagnostics.h"

namespace fieldcov::core {

namespace {

// One line of the file: its text without the line end and trailing blanks, and its number.
struct Line {
  std::string_view text;
  int number = 0;
};

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  int number = 1;
  for (std::size_t start = 0; start <= text.size(); ++number) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    while (!line.empty() && blank(line.back())) line.remove_suffix(1);
    lines.push_back({line, number});
    if (end == text.size()) break;
    start = end + 1;
  }
  return lines;
}

std::string shown(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string out;
  for (const char c : s.substr(0, kMax)) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      std::array<char, 8> buffer{};
      std::snprintf(buffer.data(), buffer.size(), "\\x%02x", u);
      out += buffer.data();
    }
  }
  return "\"" + out + (s.size() > kMax ? "...\"" : "\"");
}

// Splits "key value" at the first run of blanks; value is "" when there is none.
std::pair<std::string_view, std::string_view> key_value(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && !blank(line[i])) ++i;
  std::string_view key = line.substr(0, i);
  while (i < line.size() && blank(line[i])) ++i;
  return {key, line.substr(i)};
}

}  // namespace

bool looks_like_movingai(std::string_view text) {
  const std::size_t end = text.find('\n');
  const auto [key, value] = key_value(text.substr(0, end));
  return key == "type" && !value.starts_with('=');
}

MovingAiMap parse_movingai(std::string_view text, const std::string& source_name) {
  const std::vector<Line> lines = split_lines(text);
  auto at = [&](const Line& line, int column) {
    return SourceLocation{source_name, line.number, column};
  };
  const Line kEnd{"", lines.empty() ? 1 : lines.back().number};
  auto line_at = [&](std::size_t i) -> const Line& { return i < lines.size() ? lines[i] : kEnd; };

  // Header: type, height, width (height and width in either order), then "map".
  const Line& type_line = line_at(0);
  {
    const auto [key, value] = key_value(type_line.text);
    if (key != "type") {
      throw InputError(at(type_line, 1), "type", "a MovingAI header starting with \"type octile\"",
                       type_line.text.empty() ? "an empty line" : shown(type_line.text));
    }
    if (value != "octile") {
      throw InputError(at(type_line, static_cast<int>(value.data() - type_line.text.data()) + 1),
                       "type", "\"octile\"", value.empty() ? "nothing" : shown(value));
    }
  }
  int height = 0;
  int width = 0;
  std::size_t i = 1;
  for (; i < 3; ++i) {
    const Line& line = line_at(i);
    const auto [key, value] = key_value(line.text);
    int* target = key == "height" ? &height : key == "width" ? &width : nullptr;
    if (target == nullptr || *target != 0) {
      const char* wanted = height == 0 && width == 0 ? "\"height H\" or \"width W\""
                           : height == 0             ? "\"height H\""
                                                     : "\"width W\"";
      throw InputError(at(line, 1), height == 0 ? "height" : "width", wanted,
                       i >= lines.size()   ? "the end of the file"
                       : line.text.empty() ? "an empty line"
                                           : shown(line.text));
    }
    const int column = static_cast<int>(value.data() - line.text.data()) + 1;
    std::int64_t v = 0;
    const auto result = std::from_chars(value.data(), value.data() + value.size(), v);
    if (value.empty() || result.ec != std::errc() || result.ptr != value.data() + value.size() ||
        v < 1 || v > limits::kMaxGridSide) {
      throw InputError(at(line, column), std::string(key),
                       "an integer in [1, " + std::to_string(limits::kMaxGridSide) + "]",
                       value.empty() ? "nothing" : shown(value));
    }
    *target = static_cast<int>(v);
  }
  {
    const Line& line = line_at(3);
    if (line.text != "map") {
      throw InputError(at(line, 1), "map", "the line \"map\" after the sizes",
                       3 >= lines.size()   ? "the end of the file"
                       : line.text.empty() ? "an empty line"
                                           : shown(line.text));
    }
  }

  MovingAiMap map;
  map.cols = width;
  map.rows = height;
  map.cells.assign(static_cast<std::size_t>(width) * height, MapCell::Free);
  for (int r = 0; r < height; ++r) {
    const std::size_t li = 4 + static_cast<std::size_t>(r);
    if (li >= lines.size() || (lines[li].text.empty() && li + 1 >= lines.size())) {
      throw InputError(at(line_at(li), 1), "map",
                       std::to_string(height) + " rows (height " + std::to_string(height) + ")",
                       "the end of the file after " + std::to_string(r) +
                           (r == 1 ? " row" : " rows"));
    }
    const Line& line = lines[li];
    if (line.text.size() != static_cast<std::size_t>(width)) {
      throw InputError(
          // The column where the row should end (too long) or where it ends (too short).
          at(line, static_cast<int>(std::min(line.text.size(), static_cast<std::size_t>(width))) +
                       1),
          "map",
          "rows of " + std::to_string(width) + " characters (width " + std::to_string(width) + ")",
          "row " + std::to_string(r + 1) + " with " + std::to_string(line.text.size()) +
              (line.text.size() == 1 ? " character" : " characters"));
    }
    for (int c = 0; c < width; ++c) {
      MapCell cell = MapCell::Free;
      switch (line.text[static_cast<std::size_t>(c)]) {
        case '.':
        case 'G':
        case 'S':
          cell = MapCell::Free;
          break;
        case 'T':
        case 'W':
          cell = MapCell::Blocked;
          break;
        case '@':
        case 'O':
          cell = MapCell::Outside;
          break;
        default:
          throw InputError(at(line, c + 1), "map",
                           "'.', 'G', 'S' (passable), 'T', 'W' (obstacle) or '@', 'O' (out of "
                           "bounds) at row " +
                               std::to_string(r + 1) + ", column " + std::to_string(c + 1),
                           diag::char_text(line.text[static_cast<std::size_t>(c)]));
      }
      map.cells[static_cast<std::size_t>(r) * width + c] = cell;
    }
  }
  for (std::size_t li = 4 + static_cast<std::size_t>(height); li < lines.size(); ++li) {
    if (!lines[li].text.empty()) {
      throw InputError(at(lines[li], 1), "map",
                       "only " + std::to_string(height) + " rows (height " +
                           std::to_string(height) + ") and blank lines after them",
                       "more: " + shown(lines[li].text));
    }
  }
  return map;
}

std::string read_input_file(const std::string& path, const std::string& what) {
  return read_file_bounded(path, limits::kMaxFileBytes, what);
}

MovingAiMap load_movingai(const std::string& path) {
  return parse_movingai(read_input_file(path, "MovingAI map"), path);
}

}  // namespace fieldcov::core
