#pragma once
// Seeded random streams. std::mt19937_64 is specified bit for bit by the standard; the standard
// distributions are not, so fieldcov samples with its own functions below.
#include <cstdint>
#include <random>
#include <string>
#include <string_view>

namespace fieldcov::core {

/// One named, seeded random stream. Copyable, so a state snapshot can carry it.
class Rng {
 public:
  /// A stream derived from a run seed and a stream name ("exploration", "placement", ...).
  Rng(std::uint64_t seed, std::string_view stream);

  /// 64 uniformly random bits.
  std::uint64_t bits() { return m_engine(); }
  /// Uniform integer in [0, n), n > 0, without modulo bias (inline: the learner's hot path).
  std::uint64_t below(std::uint64_t n) {
    // Lemire's multiply-shift with rejection: the high word of x * n is uniform in [0, n) once
    // the few low words below 2^64 mod n are rejected; the division runs only on that rare path.
    U128 m = static_cast<U128>(m_engine()) * n;
    std::uint64_t low = static_cast<std::uint64_t>(m);
    if (low < n) {
      const std::uint64_t threshold = (0 - n) % n;
      while (low < threshold) {
        m = static_cast<U128>(m_engine()) * n;
        low = static_cast<std::uint64_t>(m);
      }
    }
    return static_cast<std::uint64_t>(m >> 64);
  }
  /// Uniform double in [0, 1), 53 bits of resolution.
  double uniform() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }

  bool operator==(const Rng&) const = default;

  /// The engine's whole state as text (the standard's operator<< of std::mt19937_64: 312 words
  /// and the position, exact), for checkpoints.
  std::string state() const;
  /// Restores a state() text; false (and the stream unchanged) when `text` is not one.
  bool set_state(const std::string& text);

 private:
  __extension__ typedef unsigned __int128 U128;  // GCC and Clang; -Wpedantic knows no 128-bit type
  std::mt19937_64 m_engine;
};

/// SplitMix64 finaliser: a well-mixed 64-bit function of x.
std::uint64_t mix64(std::uint64_t x);

}  // namespace fieldcov::core
