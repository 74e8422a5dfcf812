#include "core/toml_diagnostics.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace fieldcov::core::diag {

namespace {

// Names longer than this are cut in messages: one line on a terminal stays readable.
constexpr std::size_t kMaxQuoted = 40;

// Suggestions further away than this are more likely wrong than helpful.
constexpr std::size_t kMaxEdits = 2;

bool same_letter(char a, char b) {
  return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
}

}  // namespace

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return std::string(buffer.data(), result.ptr);
}

std::string quote(std::string_view s) {
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string here.
  std::string out = "\"";
  out.append(s.substr(0, kMaxQuoted));
  if (s.size() > kMaxQuoted) out += "...";
  out += '"';
  return out;
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "float";
    case toml::node_type::boolean:
      return "boolean";
    case toml::node_type::date:
      return "date";
    case toml::node_type::time:
      return "time";
    case toml::node_type::date_time:
      return "date-time";
    case toml::node_type::array:
      return "array";
    case toml::node_type::table:
      return "table";
    default:
      return "nothing";
  }
}

std::string value_text(const toml::node& node) {
  if (const auto* v = node.as_integer()) return std::to_string(v->get());
  if (const auto* v = node.as_floating_point()) return format_number(v->get());
  if (const auto* v = node.as_string()) return quote(v->get());
  if (const auto* v = node.as_boolean()) return v->get() ? "true" : "false";
  if (const auto* v = node.as_array()) return "array of " + std::to_string(v->size());
  std::ostringstream os;  // dates and times as TOML writes them
  if (const auto* v = node.as_date()) os << v->get();
  if (const auto* v = node.as_time()) os << v->get();
  if (const auto* v = node.as_date_time()) os << v->get();
  return os.str().empty() ? type_name(node) : os.str();
}

std::string found_text(const toml::node& node) {
  if (node.is_array() || node.is_table()) return type_name(node);
  return type_name(node) + " " + value_text(node);
}

std::string char_text(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7f) return std::string("'") + c + "'";
  std::array<char, 16> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "byte 0x%02x", u);
  return buffer.data();
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // One row of the dynamic-programming table, updated in place.
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min(
          {row[j] + 1, row[j - 1] + 1, diagonal + (same_letter(a[i - 1], b[j - 1]) ? 0u : 1u)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string_view> closest(std::string_view word,
                                        std::span<const std::string_view> names) {
  std::optional<std::string_view> best;
  std::size_t best_distance = kMaxEdits + 1;
  for (const std::string_view name : names) {
    const std::size_t d = edit_distance(word, name);
    if (d < best_distance && d < std::max<std::size_t>(word.size(), 1)) {
      best = name;
      best_distance = d;
    }
  }
  return best;
}

std::string suggest(std::string_view name) { return "; did you mean '" + std::string(name) + "'?"; }

std::string did_you_mean(std::string_view word, std::span<const std::string_view> names,
                         std::string_view prefix) {
  const auto best = closest(word, names);
  if (!best) return "";
  return suggest(prefix.empty() ? std::string(*best)
                                : std::string(prefix) + "." + std::string(*best));
}

std::string one_of(std::span<const std::string_view> names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += quote(names[i]);
  }
  return out;
}

std::string unknown_key(std::string_view key, std::span<const std::string_view> names,
                        std::string_view prefix) {
  return "unknown key" + did_you_mean(key, names, prefix);
}

std::size_t choice(const toml::node& node, const SourceLocation& where, const std::string& key,
                   std::span<const std::string_view> names) {
  const auto* s = node.as_string();
  if (s == nullptr) throw InputError(where, key, one_of(names), found_text(node));
  const auto it = std::find(names.begin(), names.end(), s->get());
  if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
  throw InputError(where, key, one_of(names), value_text(node) + did_you_mean(s->get(), names));
}

std::string toml_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      std::array<char, 8> buffer{};
      std::snprintf(buffer.data(), buffer.size(), "\\u%04x", u);
      out += buffer.data();
    } else {
      out += c;
    }
  }
  return out + "\"";
}

InputError invalid_toml(const toml::parse_error& e, const std::string& path) {
  const auto& begin = e.source().begin;
  return InputError::message({path, static_cast<int>(begin.line), static_cast<int>(begin.column)},
                             "", "invalid TOML: " + std::string(e.description()));
}

}  // namespace fieldcov::core::diag
