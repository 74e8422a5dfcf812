#include "discretizer/observation.h"

namespace fieldcov::discretizer {

char cell_type_char(CellType t) {
  switch (t) {
    case CellType::Uncovered:
      return '.';
    case CellType::Covered:
      return ',';
    case CellType::Obstacle:
      return '#';
    case CellType::Robot:
      return 'R';
    case CellType::OutOfBounds:
      return '@';
    case CellType::Unknown:
      return '?';
  }
  return '!';
}

std::string window_to_string(const std::vector<CellType>& window, int delta) {
  const int side = window_side(delta);
  std::string out;
  for (int r = 0; r < side; ++r) {
    for (int c = 0; c < side; ++c)
      out += cell_type_char(window[static_cast<std::size_t>(r) * side + c]);
    out += '\n';
  }
  return out;
}

}  // namespace fieldcov::discretizer
