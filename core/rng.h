#pragma once
// Seeded random streams. std::mt19937_64 is specified bit for bit by the standard; the standard
// distributions are not, so fieldcov samples with its own functions below.
#include <cstdint>
#include <random>
#include <string_view>

namespace fieldcov::core {

/// One named, seeded random stream. Copyable, so a state snapshot can carry it.
class Rng {
 public:
  /// A stream derived from a run seed and a stream name ("exploration", "placement", ...).
  Rng(std::uint64_t seed, std::string_view stream);

  /// 64 uniformly random bits.
  std::uint64_t bits() { return m_engine(); }
  /// Uniform integer in [0, n), n > 0, without modulo bias.
  std::uint64_t below(std::uint64_t n);
  /// Uniform double in [0, 1), 53 bits of resolution.
  double uniform() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }

  bool operator==(const Rng&) const = default;

 private:
  std::mt19937_64 m_engine;
};

/// SplitMix64 finaliser: a well-mixed 64-bit function of x.
std::uint64_t mix64(std::uint64_t x);

}  // namespace fieldcov::core
