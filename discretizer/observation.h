#pragma once
// A robot's observation: the (2 delta + 1)^2 window of cell types around it, in the field's fixed
// orientation, packed into a fixed-width integer key. The centre (the robot itself) is always
// Robot, so it is left out of the key.
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace fieldcov::discretizer {

/// Cell types of an observation window (the paper's five plus Unknown for unseen cells).
enum class CellType : std::uint8_t {
  Uncovered = 0,
  Covered = 1,
  Obstacle = 2,
  Robot = 3,
  OutOfBounds = 4,
  Unknown = 5,
};
/// Number of cell types; keys are written in base kCellTypes.
inline constexpr int kCellTypes = 6;
/// Window cells per 64-bit key word: 6^24 < 2^64 <= 6^25.
inline constexpr int kCellsPerWord = 24;
/// Largest supported observation radius, in cells.
inline constexpr int kMaxDelta = 6;

/// Side of the window for radius delta, in cells.
constexpr int window_side(int delta) { return 2 * delta + 1; }
/// Cells of the window that go into the key (all but the centre).
constexpr int key_cells(int delta) { return window_side(delta) * window_side(delta) - 1; }
/// 64-bit words of the key for radius delta: 1 up to delta 2, 2 for delta 3, 4, then 8.
constexpr int key_words(int delta) {
  const int need = (key_cells(delta) + kCellsPerWord - 1) / kCellsPerWord;
  return need <= 1 ? 1 : need <= 2 ? 2 : need <= 4 ? 4 : 8;
}

/// A packed observation of W 64-bit words. Word j holds window cells [24 j, 24 j + 24) in base 6,
/// the first cell most significant.
template <int W>
struct ObsKey {
  std::array<std::uint64_t, W> w{};

  // Word-wise comparisons: the defaulted std::array ones call memcmp, which dominated profiles.
  friend bool operator==(const ObsKey& a, const ObsKey& b) {
    for (int j = 0; j < W; ++j) {
      if (a.w[j] != b.w[j]) return false;
    }
    return true;
  }
  friend bool operator<(const ObsKey& a, const ObsKey& b) {
    for (int j = 0; j < W; ++j) {
      if (a.w[j] != b.w[j]) return a.w[j] < b.w[j];
    }
    return false;
  }

  template <typename H>
  friend H AbslHashValue(H h, const ObsKey& k) {
    if constexpr (W == 1) {
      return H::combine(std::move(h), k.w[0]);
    } else {
      return H::combine_contiguous(std::move(h), k.w.data(), W);
    }
  }
};

/// Packs key cells (window order, row-major from the top-left, centre skipped) into a key.
template <int W>
ObsKey<W> pack(std::span<const CellType> cells) {
  ObsKey<W> key;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    auto& word = key.w[i / kCellsPerWord];
    word = word * kCellTypes + static_cast<std::uint64_t>(cells[i]);
  }
  return key;
}

/// Unpacks a key into the full window (row-major from the top-left), centre set to Robot.
template <int W>
std::vector<CellType> decode(const ObsKey<W>& key, int delta) {
  const int n = key_cells(delta);
  std::vector<CellType> cells(static_cast<std::size_t>(n));
  for (int word = 0; word * kCellsPerWord < n; ++word) {
    std::uint64_t v = key.w[word];
    const int first = word * kCellsPerWord;
    const int last = std::min(n, first + kCellsPerWord);
    for (int i = last - 1; i >= first; --i) {
      cells[i] = static_cast<CellType>(v % kCellTypes);
      v /= kCellTypes;
    }
  }
  const int centre = n / 2;
  cells.insert(cells.begin() + centre, CellType::Robot);
  return cells;
}

/// One character per cell type, for printing windows: '.' uncovered, ',' covered, '#' obstacle,
/// 'R' robot, '@' out of bounds, '?' unknown.
char cell_type_char(CellType t);
/// A window as text, one row per line.
std::string window_to_string(const std::vector<CellType>& window, int delta);

}  // namespace fieldcov::discretizer
