#pragma once
// Number formatting for output files: shortest round-trip text, identical on every run.
#include <charconv>
#include <cstdint>
#include <string>

namespace fieldcov::app {

/// Shortest text that reads back to exactly `v`.
inline std::string fmt_double(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

/// Fixed-point text with `digits` decimals, for human-facing tables.
std::string fmt_fixed(double v, int digits);

/// printf's text as a string, for report lines that tests can read before they are printed.
std::string fmt_printf(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace fieldcov::app
