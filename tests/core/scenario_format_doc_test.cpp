// docs/scenario-format.md against the schema: every key core::known_keys() lists has exactly one
// documented row, every documented key is in the schema, and every row says its type, default,
// range and meaning. A key added to core/scenario.cpp's schema() without its row (or a row left
// behind when a key goes) fails here, naming the key.
#include <cstddef>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/scenario.h"

namespace fieldcov::core {
namespace {

// One row of a key table: the dotted key and its other cells, trimmed.
struct KeyRow {
  std::string key;
  std::vector<std::string> cells;  // type, default, range, meaning (as many as the row has)
  int line = 0;                    // in the markdown file, from 1
};

std::string trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return std::string(s);
}

// The cells of a markdown table row "| a | b | c |" (a `\|` inside a cell is not a separator).
std::vector<std::string> split_row(std::string_view line) {
  std::vector<std::string> cells;
  std::string line_text = trim(line);
  std::string_view text = line_text;
  if (text.empty() || text.front() != '|') return cells;
  text.remove_prefix(1);
  if (!text.empty() && text.back() == '|') text.remove_suffix(1);
  std::string cell;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 1 < text.size() && text[i + 1] == '|') {
      cell += "\\|";
      ++i;
    } else if (text[i] == '|') {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += text[i];
    }
  }
  cells.push_back(trim(cell));
  return cells;
}

// The rows of every key table: a table whose header's first cell is "key". Its rows' first cells
// must be one dotted key in backticks. Problems (a row that is not a key, a header of the wrong
// shape) are appended to `problems`.
std::vector<KeyRow> key_rows(const std::string& markdown, std::vector<std::string>& problems) {
  enum class Table { None, KeyHeader, Key, Other };
  std::vector<KeyRow> rows;
  std::istringstream in(markdown);
  std::string line;
  int number = 0;
  Table table = Table::None;
  bool in_fence = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.rfind("```", 0) == 0) in_fence = !in_fence;
    if (in_fence || t.empty() || t.front() != '|') {
      table = Table::None;
      continue;
    }
    const std::vector<std::string> cells = split_row(t);
    switch (table) {
      case Table::None:  // a table starts: is it a key table?
        if (cells[0] == "key") {
          const std::vector<std::string> want = {"key", "type", "default", "range", "meaning"};
          if (cells != want) {
            problems.push_back("line " + std::to_string(number) +
                               ": a key table's header must be | key | type | default | range "
                               "| meaning |");
          }
          table = Table::KeyHeader;
        } else {
          table = Table::Other;  // map characters, exit codes, ...
        }
        continue;
      case Table::KeyHeader:  // the |---|---| line
        table = Table::Key;
        continue;
      case Table::Other:
        continue;
      case Table::Key:
        break;
    }
    const std::string& first = cells[0];
    if (first.size() < 3 || first.front() != '`' || first.back() != '`' ||
        first.find('`', 1) != first.size() - 1) {
      problems.push_back("line " + std::to_string(number) +
                         ": the first cell of a key table row must be one dotted key in "
                         "backticks, got '" +
                         first + "'");
      continue;
    }
    KeyRow row;
    row.key = first.substr(1, first.size() - 2);
    row.cells.assign(cells.begin() + 1, cells.end());
    row.line = number;
    rows.push_back(std::move(row));
  }
  return rows;
}

// Everything wrong with `markdown` as the documentation of `keys`; empty when it is right.
std::vector<std::string> check_doc(const std::string& markdown,
                                   const std::vector<std::string>& keys) {
  std::vector<std::string> problems;
  const std::vector<KeyRow> rows = key_rows(markdown, problems);
  const char* const kCellNames[] = {"type", "default", "range", "meaning"};
  std::map<std::string, int> documented;  // key -> line of its first row
  for (const KeyRow& row : rows) {
    const std::string where = "line " + std::to_string(row.line) + ", " + row.key + ": ";
    if (const auto it = documented.find(row.key); it != documented.end()) {
      problems.push_back(where + "documented twice (first on line " + std::to_string(it->second) +
                         ")");
      continue;
    }
    documented.emplace(row.key, row.line);
    if (row.cells.size() != 4) {
      problems.push_back(where + "expected 5 cells (key, type, default, range, meaning), got " +
                         std::to_string(row.cells.size() + 1));
    }
    for (std::size_t i = 0; i < 4 && i < row.cells.size(); ++i) {
      if (row.cells[i].empty()) problems.push_back(where + "empty " + kCellNames[i] + " cell");
    }
  }
  const std::set<std::string> schema(keys.begin(), keys.end());
  for (const std::string& key : keys) {
    if (documented.count(key) == 0) {
      problems.push_back(key + ": in the schema (core::known_keys()) but not documented");
    }
  }
  for (const auto& [key, line] : documented) {
    if (schema.count(key) == 0) {
      problems.push_back("line " + std::to_string(line) + ", " + key +
                         ": documented but not in the schema (core::known_keys())");
    }
  }
  return problems;
}

std::string read_doc() {
  const std::string path = std::string(FIELDCOV_SOURCE_DIR) + "/docs/scenario-format.md";
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string joined(const std::vector<std::string>& problems) {
  std::string out;
  for (const std::string& p : problems) out += "  " + p + "\n";
  return out;
}

TEST(ScenarioFormatDoc, EveryKeyOfTheSchemaHasOneCompleteRow) {
  const std::string doc = read_doc();
  ASSERT_FALSE(doc.empty());
  const std::vector<std::string>& keys = known_keys();
  ASSERT_GT(keys.size(), 40u);  // the schema as of this test: 44 keys
  const std::vector<std::string> problems = check_doc(doc, keys);
  EXPECT_TRUE(problems.empty()) << "docs/scenario-format.md against core::known_keys():\n"
                                << joined(problems);
}

// The checker itself: each kind of mistake is reported, naming the key.
constexpr const char* kGood = R"(# Keys

| key | type | default | range | meaning |
|---|---|---|---|---|
| `a.x` | integer | 1 | >= 1 | the x |
| `a.y` | string | "p" | "p" or "q" | the y, with a \| bar |

| character | meaning |
|---|---|
| `#` | blocked |
)";

TEST(ScenarioFormatDoc, CheckerAcceptsACompleteDoc) {
  EXPECT_TRUE(check_doc(kGood, {"a.x", "a.y"}).empty()) << joined(check_doc(kGood, {"a.x", "a.y"}));
}

TEST(ScenarioFormatDoc, CheckerNamesAMissingKey) {
  const std::vector<std::string> problems = check_doc(kGood, {"a.x", "a.y", "a.z"});
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_NE(problems[0].find("a.z: in the schema"), std::string::npos) << problems[0];
}

TEST(ScenarioFormatDoc, CheckerNamesAKeyNotInTheSchema) {
  const std::vector<std::string> problems = check_doc(kGood, {"a.x"});
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_NE(problems[0].find("a.y: documented but not in the schema"), std::string::npos)
      << problems[0];
}

TEST(ScenarioFormatDoc, CheckerNamesEmptyAndMissingCellsAndRepeats) {
  const std::string doc = std::string(kGood) +
                          "\n| key | type | default | range | meaning |\n|---|---|---|---|---|\n"
                          "| `a.z` | float |  | > 0 | the z |\n"
                          "| `a.w` | float | 1 | > 0 |\n"
                          "| `a.x` | integer | 1 | >= 1 | again |\n";
  const std::vector<std::string> problems = check_doc(doc, {"a.x", "a.y", "a.z", "a.w"});
  ASSERT_EQ(problems.size(), 3u) << joined(problems);
  EXPECT_NE(problems[0].find("a.z: empty default cell"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("a.w: expected 5 cells"), std::string::npos) << problems[1];
  EXPECT_NE(problems[2].find("a.x: documented twice"), std::string::npos) << problems[2];
}

}  // namespace
}  // namespace fieldcov::core
