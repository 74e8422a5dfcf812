#pragma once
// Bad input (scenario files, flags, policy files) raises InputError; broken invariants use
// FIELDCOV_ASSERT.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace fieldcov::core {

/// Where in an input a problem sits. line/column are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;  ///< file path as the user gave it, or a pseudo-source such as "--set"
  int line = 0;
  int column = 0;
};

/// An error in user input. what() reads "file:line:col: key: expected X, got Y".
class InputError : public std::runtime_error {
 public:
  /// Builds the message from its parts; empty parts are left out.
  InputError(SourceLocation where, std::string key, std::string expected, std::string found);
  /// A free-form message with a location and key (for problems that are not "expected X, got Y").
  static InputError message(SourceLocation where, std::string key, std::string text);

  const SourceLocation& where() const { return m_where; }
  const std::string& key() const { return m_key; }

 private:
  InputError(SourceLocation where, std::string key, std::string full, int);
  SourceLocation m_where;
  std::string m_key;
};

/// Formats "file:line:col" (parts that are unknown are left out).
std::string format_location(const SourceLocation& where);

[[noreturn]] void assert_fail(const char* expr, const char* file, int line);

}  // namespace fieldcov::core

/// Invariant check, active in every build type: a failure is a programming error, not bad input.
#define FIELDCOV_ASSERT(expr) \
  ((expr) ? static_cast<void>(0) : ::fieldcov::core::assert_fail(#expr, __FILE__, __LINE__))
