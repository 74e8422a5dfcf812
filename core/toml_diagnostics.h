#pragma once
// The words of TOML input errors, shared by every TOML loader (the scenario loader, the sweep
// loader), so that the same mistake gets the same answer whichever file it is made in:
//
//   wrong type     test.toml:8:10: sensing.radius: expected an integer, got float 2.5
//   unknown key    test.toml:8:1: learner.alpah: unknown key; did you mean 'learner.alpha'?
//   bad value      test.toml:8:10: robots.radius: expected > 0, got -0.3
//   bad choice     sweep.toml:3:11: policy: expected "qlearning", ... or "planner", got
//                  "frontiers"; did you mean 'frontier'?
//
// A type error shows the type and the value (found_text), a range error the value alone
// (value_text). The file:line:column and key come from core::InputError.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "core/error.h"

namespace fieldcov::core::diag {

/// Shortest round-trip text of a number ("0.1", "5", "1e+300"); "nan", "inf", "-inf".
std::string format_number(double v);

/// `s` in double quotes as written by a user; cut to 40 characters and "..." when longer.
std::string quote(std::string_view s);

/// The TOML type of a node: "string", "integer", "float", "boolean", "date", "time",
/// "date-time", "array" or "table".
std::string type_name(const toml::node& node);

/// The value as a user would write it: -0.3, 5, "disc", true, 2020-05-01, "array of 3"; a table
/// by its type.
std::string value_text(const toml::node& node);

/// For type errors: the type, then the value ("string \"abc\"", "integer 3"); arrays and tables
/// by their type alone.
std::string found_text(const toml::node& node);

/// One character of a picture (a map row) for messages: 'x' when printable, else "byte 0x01".
std::string char_text(char c);

/// Levenshtein distance, ignoring ASCII case (so "COUNT" is next to "count").
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The name in `names` closest to `word`: within two edits and fewer edits than `word` has
/// characters (so "x" is not "corrected" to "y"); the first of equally close names. nullopt when
/// nothing is close.
std::optional<std::string_view> closest(std::string_view word,
                                        std::span<const std::string_view> names);

/// "; did you mean 'NAME'?".
std::string suggest(std::string_view name);

/// suggest(prefix.closest) when a name is close to `word`, else "". `prefix` (may be empty) is
/// joined with a dot, for names at one level of a dotted key.
std::string did_you_mean(std::string_view word, std::span<const std::string_view> names,
                         std::string_view prefix = {});

/// The names quoted, as a choice: "a", "b" or "c".
std::string one_of(std::span<const std::string_view> names);

/// "unknown key" and, when one of `names` is close, "; did you mean 'prefix.name'?".
std::string unknown_key(std::string_view key, std::span<const std::string_view> names,
                        std::string_view prefix = {});

/// Index in `names` of the string `node` holds. Throws InputError at `where` for `key`:
/// "expected "a" or "b", got integer 3" when it is not a string, "expected "a" or "b", got
/// "c"; did you mean 'a'?" when it is none of them.
std::size_t choice(const toml::node& node, const SourceLocation& where, const std::string& key,
                   std::span<const std::string_view> names);

/// A TOML basic string holding `s` verbatim (quotes, backslashes and control characters
/// escaped), for writing a value back as TOML: overrides, a sweep's canonical value text.
std::string toml_string(std::string_view s);

/// The InputError for a TOML syntax error in `path`, at the error's line and column.
InputError invalid_toml(const toml::parse_error& e, const std::string& path);

}  // namespace fieldcov::core::diag
