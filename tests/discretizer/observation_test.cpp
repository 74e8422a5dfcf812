#include "discretizer/observation.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace fieldcov::discretizer {
namespace {

TEST(ObservationKey, WordsPerRadius) {
  EXPECT_EQ(key_cells(1), 8);
  EXPECT_EQ(key_cells(2), 24);
  EXPECT_EQ(key_cells(3), 48);
  EXPECT_EQ(key_words(1), 1);
  EXPECT_EQ(key_words(2), 1);  // 6^24 < 2^64: delta 2 fits one 64-bit word
  EXPECT_EQ(key_words(3), 2);  // 128-bit up to delta 3
  EXPECT_EQ(key_words(4), 4);
  EXPECT_EQ(key_words(6), 8);
}

TEST(ObservationKey, LargestDelta2WindowFitsOneWord) {
  // All 24 cells Unknown (digit 5) is the largest key: 6^24 - 1, below 2^64.
  std::vector<CellType> cells(24, CellType::Unknown);
  const ObsKey<1> k = pack<1>(cells);
  std::uint64_t pow24 = 1;
  for (int i = 0; i < 24; ++i) pow24 *= 6;  // 6^24 fits in 64 bits ...
  EXPECT_EQ(k.w[0], pow24 - 1);
  EXPECT_GT(pow24, std::numeric_limits<std::uint64_t>::max() / 6);  // ... 6^25 would not
}

template <int W>
void round_trip(int delta, std::mt19937_64& rng) {
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<CellType> cells(static_cast<std::size_t>(key_cells(delta)));
    for (auto& c : cells) c = static_cast<CellType>(rng() % kCellTypes);
    const ObsKey<W> key = pack<W>(cells);
    const std::vector<CellType> window = decode(key, delta);
    ASSERT_EQ(static_cast<int>(window.size()), window_side(delta) * window_side(delta));
    const std::size_t centre = window.size() / 2;
    EXPECT_EQ(window[centre], CellType::Robot);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      ASSERT_EQ(window[i < centre ? i : i + 1], cells[i]) << "cell " << i;
    }
  }
}

TEST(ObservationKey, PackDecodeRoundTripEveryWidth) {
  std::mt19937_64 rng(42);
  round_trip<1>(1, rng);
  round_trip<1>(2, rng);
  round_trip<2>(3, rng);
  round_trip<4>(4, rng);
  round_trip<8>(5, rng);
  round_trip<8>(6, rng);
}

TEST(ObservationKey, WindowsDifferingInOneCellGiveDifferentKeys) {
  std::vector<CellType> a(48, CellType::Covered);
  const ObsKey<2> base = pack<2>(a);
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::vector<CellType> b = a;
    b[i] = CellType::Obstacle;
    EXPECT_FALSE(pack<2>(b) == base) << "cell " << i;
  }
}

TEST(ObservationKey, OrderingIsLexicographicByWord) {
  ObsKey<2> a{{1, 5}}, b{{1, 6}}, c{{2, 0}};
  EXPECT_TRUE(a < b);
  EXPECT_TRUE(b < c);
  EXPECT_FALSE(c < a);
  EXPECT_FALSE(a < a);
}

TEST(ObservationKey, WindowToString) {
  std::vector<CellType> cells(8, CellType::Covered);
  cells[0] = CellType::OutOfBounds;
  cells[7] = CellType::Robot;
  EXPECT_EQ(window_to_string(decode(pack<1>(cells), 1), 1), "@,,\n,R,\n,,R\n");
}

}  // namespace
}  // namespace fieldcov::discretizer
