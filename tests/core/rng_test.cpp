#include "core/rng.h"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace fieldcov::core {
namespace {

std::vector<std::uint64_t> draw(Rng rng, int n) {
  std::vector<std::uint64_t> out;
  for (int i = 0; i < n; ++i) out.push_back(rng.bits());
  return out;
}

TEST(Rng, SameSeedAndStreamGiveTheSameSequence) {
  EXPECT_EQ(draw(Rng(1111, "exploration"), 100), draw(Rng(1111, "exploration"), 100));
  Rng a(7, "placement");
  Rng b(7, "placement");
  EXPECT_EQ(a, b);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(a.below(17), b.below(17));
    EXPECT_EQ(a.uniform(), b.uniform());
  }
  EXPECT_EQ(a, b);
}

TEST(Rng, DifferentStreamsOrSeedsDiffer) {
  EXPECT_NE(draw(Rng(1111, "exploration"), 8), draw(Rng(1111, "placement"), 8));
  EXPECT_NE(draw(Rng(1111, "exploration"), 8), draw(Rng(1112, "exploration"), 8));
  EXPECT_NE(draw(Rng(0, ""), 8), draw(Rng(0, "a"), 8));
}

TEST(Rng, CopiesContinueIdentically) {
  Rng a(3, "physics");
  a.bits();
  Rng b = a;
  EXPECT_EQ(draw(a, 10), draw(b, 10));
}

TEST(Rng, BelowStaysInRangeAndHitsEveryValue) {
  Rng rng(42, "below");
  for (std::uint64_t n : {1ull, 2ull, 3ull, 7ull, 10ull, 64ull}) {
    std::vector<int> hits(n, 0);
    for (int i = 0; i < 2000; ++i) {
      const std::uint64_t v = rng.below(n);
      ASSERT_LT(v, n);
      ++hits[v];
    }
    for (std::uint64_t v = 0; v < n; ++v) EXPECT_GT(hits[v], 0) << "n = " << n << ", v = " << v;
  }
  // A range that is not a power of two and close to 2^64 still stays in range.
  const std::uint64_t big = (1ull << 63) + 12345;
  for (int i = 0; i < 100; ++i) EXPECT_LT(rng.below(big), big);
}

TEST(Rng, UniformIsInTheHalfOpenUnitInterval) {
  Rng rng(5, "uniform");
  double lo = 1.0;
  double hi = 0.0;
  double sum = 0.0;
  constexpr int kDraws = 10000;
  for (int i = 0; i < kDraws; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_LT(lo, 0.01);
  EXPECT_GT(hi, 0.99);
  EXPECT_NEAR(sum / kDraws, 0.5, 0.02);
}

}  // namespace
}  // namespace fieldcov::core
