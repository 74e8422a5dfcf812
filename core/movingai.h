#pragma once
// MovingAI grid benchmark maps (the `.map` format of movingai.com/benchmarks):
//
//   type octile
//   height H
//   width W
//   map
//   <H rows of W characters>
//
// The header keys come in that order, one per line, each key and value separated by blanks.
// Characters: '.' and 'G' (ground) and 'S' (swamp) are passable; 'T' (trees) and 'W' (water) are
// obstacles inside the field (MapCell::Blocked); '@' and 'O' are out of bounds (MapCell::Outside),
// as MovingAI defines them. CRLF line ends, trailing blanks and trailing empty lines are tolerated.
#include <string>
#include <string_view>

#include "core/scenario.h"

namespace fieldcov::core {

/// A parsed MovingAI map.
struct MovingAiMap {
  int cols = 0;                ///< width
  int rows = 0;                ///< height
  std::vector<MapCell> cells;  ///< row-major, rows * cols, row 0 the first map line
};

/// Parses the text of a .map file; `source_name` names it in errors. Throws InputError
/// ("file:line:col: movingai: expected X, got Y") for a wrong or missing header line, sizes that
/// are not integers in 1..limits::kMaxGridSide, a row of the wrong length, too few or too many
/// rows and unknown characters.
MovingAiMap parse_movingai(std::string_view text, const std::string& source_name);

/// Reads and parses a .map file. Throws InputError when it cannot be read or is larger than
/// limits::kMaxFileBytes.
MovingAiMap load_movingai(const std::string& path);

/// Reads a whole input file of at most limits::kMaxFileBytes; `what` names it in errors
/// ("scenario", "MovingAI map"). Throws InputError when the file is missing, a folder, unreadable
/// or too large.
std::string read_input_file(const std::string& path, const std::string& what);

/// Whether text looks like a MovingAI map: its first line's first word is "type".
bool looks_like_movingai(std::string_view text);

}  // namespace fieldcov::core
