// The shared words of TOML input errors (core/toml_diagnostics.h): type names, value and
// found-value text, edit distance and "did you mean", choices and syntax errors.
#include "core/toml_diagnostics.h"

#include <array>
#include <limits>
#include <string>
#include <string_view>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace fieldcov::core::diag {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// One document holding a value of every TOML type, keyed by what it holds.
const toml::table& values() {
  static const toml::table doc = toml::parse(R"(
s = "disc"
i = -7
f = -0.3
whole = 2.0
b = true
d = 2020-05-01
t = 07:32:00
dt = 2020-05-01T07:32:00Z
a = [1, 2, 3]
tab = {x = 1}
long = "0123456789012345678901234567890123456789abc"
)");
  return doc;
}

const toml::node& node(std::string_view key) {
  const toml::node* n = values().get(key);
  EXPECT_NE(n, nullptr) << key;
  return *n;
}

TEST(TomlDiagnostics, FormatNumberIsShortestRoundTrip) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(5.0), "5");
  EXPECT_EQ(format_number(-0.3), "-0.3");
  EXPECT_EQ(format_number(1e300), "1e+300");
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(TomlDiagnostics, QuoteCutsLongText) {
  EXPECT_EQ(quote("disc"), "\"disc\"");
  EXPECT_EQ(quote(""), "\"\"");
  const std::string forty(40, 'x');
  EXPECT_EQ(quote(forty), "\"" + forty + "\"");
  EXPECT_EQ(quote(forty + "yz"), "\"" + forty + "...\"");
}

TEST(TomlDiagnostics, TypeNames) {
  EXPECT_EQ(type_name(node("s")), "string");
  EXPECT_EQ(type_name(node("i")), "integer");
  EXPECT_EQ(type_name(node("f")), "float");
  EXPECT_EQ(type_name(node("b")), "boolean");
  EXPECT_EQ(type_name(node("d")), "date");
  EXPECT_EQ(type_name(node("t")), "time");
  EXPECT_EQ(type_name(node("dt")), "date-time");
  EXPECT_EQ(type_name(node("a")), "array");
  EXPECT_EQ(type_name(node("tab")), "table");
}

TEST(TomlDiagnostics, ValueTextIsWhatTheUserWrote) {
  EXPECT_EQ(value_text(node("s")), "\"disc\"");
  EXPECT_EQ(value_text(node("i")), "-7");
  EXPECT_EQ(value_text(node("f")), "-0.3");
  EXPECT_EQ(value_text(node("whole")), "2");
  EXPECT_EQ(value_text(node("b")), "true");
  EXPECT_EQ(value_text(node("a")), "array of 3");
  EXPECT_EQ(value_text(node("tab")), "table");
  EXPECT_EQ(value_text(node("d")), "2020-05-01");
  EXPECT_EQ(value_text(node("t")), "07:32:00");
  EXPECT_EQ(value_text(node("dt")), "2020-05-01T07:32:00Z");
  EXPECT_EQ(value_text(node("long")), "\"0123456789012345678901234567890123456789...\"");
}

TEST(TomlDiagnostics, FoundTextNamesTheTypeThenTheValue) {
  EXPECT_EQ(found_text(node("s")), "string \"disc\"");
  EXPECT_EQ(found_text(node("i")), "integer -7");
  EXPECT_EQ(found_text(node("f")), "float -0.3");
  EXPECT_EQ(found_text(node("b")), "boolean true");
  EXPECT_EQ(found_text(node("a")), "array");
  EXPECT_EQ(found_text(node("tab")), "table");
  EXPECT_EQ(found_text(node("d")), "date 2020-05-01");
}

TEST(TomlDiagnostics, CharTextShowsPrintablesAndBytes) {
  EXPECT_EQ(char_text('x'), "'x'");
  EXPECT_EQ(char_text('#'), "'#'");
  EXPECT_EQ(char_text(' '), "byte 0x20");  // a space would be invisible between quotes
  EXPECT_EQ(char_text('\t'), "byte 0x09");
  EXPECT_EQ(char_text('\x7f'), "byte 0x7f");
  EXPECT_EQ(char_text(static_cast<char>(0xc3)), "byte 0xc3");
}

TEST(TomlDiagnostics, EditDistanceIgnoresCase) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("alpah", "alpha"), 2u);  // a swap is two edits
  EXPECT_EQ(edit_distance("COUNT", "count"), 0u);
  EXPECT_EQ(edit_distance("Seeds", "sedes"), 2u);
}

constexpr std::array<std::string_view, 4> kNames = {"alpha", "gamma", "episodes", "max_steps"};

TEST(TomlDiagnostics, ClosestWithinTwoEdits) {
  EXPECT_EQ(closest("alpah", kNames), "alpha");
  EXPECT_EQ(closest("episode", kNames), "episodes");
  EXPECT_EQ(closest("MAX_STEPS", kNames), "max_steps");
  EXPECT_EQ(closest("zzz", kNames), std::nullopt);
  EXPECT_EQ(closest("epi", kNames), std::nullopt);  // five edits away
  // Never "corrects" a word into one as far as its own length: "x" is not a typo of "y".
  constexpr std::array<std::string_view, 1> kOne = {"y"};
  EXPECT_EQ(closest("x", kOne), std::nullopt);
  // Equally close: the first name given.
  constexpr std::array<std::string_view, 2> kTie = {"cat", "cut"};
  EXPECT_EQ(closest("cot", kTie), "cat");
  EXPECT_EQ(closest("anything", std::span<const std::string_view>()), std::nullopt);
}

TEST(TomlDiagnostics, DidYouMeanJoinsThePrefix) {
  EXPECT_EQ(did_you_mean("alpah", kNames), "; did you mean 'alpha'?");
  EXPECT_EQ(did_you_mean("alpah", kNames, "learner"), "; did you mean 'learner.alpha'?");
  EXPECT_EQ(did_you_mean("zzz", kNames, "learner"), "");
  EXPECT_EQ(suggest("robots.count"), "; did you mean 'robots.count'?");
}

TEST(TomlDiagnostics, UnknownKey) {
  EXPECT_EQ(unknown_key("gamm", kNames, "learner"), "unknown key; did you mean 'learner.gamma'?");
  EXPECT_EQ(unknown_key("zoom", kNames), "unknown key");
}

TEST(TomlDiagnostics, OneOf) {
  constexpr std::array<std::string_view, 1> kOne = {"grid"};
  constexpr std::array<std::string_view, 2> kTwo = {"grid", "physics"};
  constexpr std::array<std::string_view, 3> kThree = {"a", "b", "c"};
  EXPECT_EQ(one_of(kOne), "\"grid\"");
  EXPECT_EQ(one_of(kTwo), "\"grid\" or \"physics\"");
  EXPECT_EQ(one_of(kThree), "\"a\", \"b\" or \"c\"");
}

// The message of the InputError `choice` throws for `text` (a test failure when none).
std::string choice_error(const std::string& text) {
  constexpr std::array<std::string_view, 2> kLearners = {"paper", "tuned"};
  const toml::table doc = toml::parse("learner = " + text);
  try {
    choice(*doc.get("learner"), {"sweep.toml", 3, 12}, "learner", kLearners);
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "learner");
    EXPECT_EQ(e.where().line, 3);
    return e.what();
  }
  ADD_FAILURE() << "no error for " << text;
  return "";
}

TEST(TomlDiagnostics, ChoiceReturnsTheIndex) {
  constexpr std::array<std::string_view, 3> kThree = {"a", "b", "c"};
  const toml::table doc = toml::parse("x = \"c\"\ny = \"a\"");
  EXPECT_EQ(choice(*doc.get("x"), {}, "x", kThree), 2u);
  EXPECT_EQ(choice(*doc.get("y"), {}, "y", kThree), 0u);
}

TEST(TomlDiagnostics, ChoiceRefusesOtherWordsWithASuggestion) {
  EXPECT_EQ(choice_error("\"tunned\""),
            "sweep.toml:3:12: learner: expected \"paper\" or \"tuned\", got \"tunned\"; did you "
            "mean 'tuned'?");
  EXPECT_EQ(choice_error("\"Paper\""),  // case matters for values, but the hint finds it
            "sweep.toml:3:12: learner: expected \"paper\" or \"tuned\", got \"Paper\"; did you "
            "mean 'paper'?");
  EXPECT_EQ(choice_error("\"greedy\""),
            "sweep.toml:3:12: learner: expected \"paper\" or \"tuned\", got \"greedy\"");
}

TEST(TomlDiagnostics, ChoiceRefusesOtherTypesNamingTheType) {
  EXPECT_EQ(choice_error("3"),
            "sweep.toml:3:12: learner: expected \"paper\" or \"tuned\", got integer 3");
  EXPECT_EQ(choice_error("[\"paper\"]"),
            "sweep.toml:3:12: learner: expected \"paper\" or \"tuned\", got array");
}

TEST(TomlDiagnostics, TomlStringEscapesAndReadsBack) {
  EXPECT_EQ(toml_string("disc"), "\"disc\"");
  EXPECT_EQ(toml_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(toml_string("tab\there"), "\"tab\\u0009here\"");
  const std::string nasty = "q\"\\\n\x01\x7f end";
  const toml::table doc = toml::parse("v = " + toml_string(nasty));
  EXPECT_EQ(doc["v"].value<std::string>(), nasty);
}

TEST(TomlDiagnostics, InvalidTomlNamesLineAndColumn) {
  try {
    (void)toml::parse("a = 1\nb = [\n", std::string_view("x.toml"));
    FAIL() << "toml++ accepted an unclosed array";
  } catch (const toml::parse_error& e) {
    const InputError error = invalid_toml(e, "x.toml");
    EXPECT_THAT(error.what(), StartsWith("x.toml:"));
    EXPECT_THAT(error.what(), HasSubstr(": invalid TOML: "));
    EXPECT_GE(error.where().line, 2);
    EXPECT_GT(error.where().column, 0);
    EXPECT_EQ(error.key(), "");
  }
}

}  // namespace
}  // namespace fieldcov::core::diag
