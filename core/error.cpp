#include "core/error.h"

#include <sstream>

namespace fieldcov::core {

std::string format_location(const SourceLocation& where) {
  std::ostringstream out;
  out << (where.file.empty() ? std::string("<input>") : where.file);
  if (where.line > 0) {
    out << ':' << where.line;
    if (where.column > 0) out << ':' << where.column;
  }
  return out.str();
}

namespace {
std::string compose(const SourceLocation& where, const std::string& key, const std::string& body) {
  std::string out = format_location(where) + ": ";
  if (!key.empty()) out += key + ": ";
  return out + body;
}
}  // namespace

InputError::InputError(SourceLocation where, std::string key, std::string expected,
                       std::string found)
    : std::runtime_error(
          compose(where, key, "expected " + expected + (found.empty() ? "" : ", got " + found))),
      m_where(std::move(where)),
      m_key(std::move(key)) {}

InputError::InputError(SourceLocation where, std::string key, std::string full, int)
    : std::runtime_error(std::move(full)), m_where(std::move(where)), m_key(std::move(key)) {}

InputError InputError::message(SourceLocation where, std::string key, std::string text) {
  std::string full = compose(where, key, text);
  return InputError(std::move(where), std::move(key), std::move(full), 0);
}

void assert_fail(const char* expr, const char* file, int line) {
  std::fprintf(stderr, "fieldcov: internal error: assertion '%s' failed at %s:%d\n", expr, file,
               line);
  std::abort();
}

}  // namespace fieldcov::core
