#include "core/rng.h"

#include <sstream>

namespace fieldcov::core {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

namespace {
std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}
}  // namespace

Rng::Rng(std::uint64_t seed, std::string_view stream)
    : m_engine(mix64(mix64(seed) ^ fnv1a(stream))) {}

std::string Rng::state() const {
  std::ostringstream out;
  out << m_engine;
  return out.str();
}

bool Rng::set_state(const std::string& text) {
  std::istringstream in(text);
  std::mt19937_64 engine;
  in >> engine;
  if (in.fail()) return false;
  in >> std::ws;
  if (!in.eof()) return false;
  m_engine = engine;
  return true;
}

}  // namespace fieldcov::core
