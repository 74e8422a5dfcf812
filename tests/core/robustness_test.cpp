// The loader on hostile input: truncated files, random bytes, huge numbers, NaN and infinities,
// deep nesting and enormous arrays. Every case ends in a core::InputError (or, for a valid prefix,
// a scenario), quickly: never a crash, a hang or another exception.
#include <chrono>
#include <exception>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/movingai.h"
#include "core/rng.h"
#include "core/scenario.h"

namespace fieldcov::core {
namespace {

using ::testing::HasSubstr;

enum class Outcome { Loaded, InputError };

// Loads `text`; fails the test on any exception that is not an InputError.
Outcome try_load(const std::string& text, std::string* message = nullptr) {
  try {
    load_scenario_string(text, "fuzz.toml");
    return Outcome::Loaded;
  } catch (const InputError& e) {
    if (message != nullptr) *message = e.what();
    return Outcome::InputError;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what() << "\nfor input of " << text.size()
                  << " bytes: " << text.substr(0, 200);
  }
  return Outcome::InputError;
}

// Expects an InputError whose message contains `part`, within `seconds`.
void expect_error(const std::string& text, const std::string& part, double seconds = 5.0) {
  const auto start = std::chrono::steady_clock::now();
  std::string message;
  EXPECT_EQ(try_load(text, &message), Outcome::InputError) << text.substr(0, 200);
  EXPECT_THAT(message, HasSubstr(part));
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(took, seconds) << text.substr(0, 80);
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

constexpr const char* kMetric = R"(name = "metric"
seed = 5
[field]
cell_size = 1.0
boundary = [[0,0],[20,0],[20,6],[6,6],[6,15],[0,15]]
holes = [[[8,2],[10,2],[10,4],[8,4]]]
[[field.obstacle]]
polygon = [[2,2],[4,2],[3,5]]
[[field.obstacle]]
circle = {center = [3, 10], radius = 1.5}
[robots]
count = 2
starts_unit = "metre"
starts = [[1.5, 1.5], [14.5, 4.5]]
min_separation = 2
)";

TEST(Robustness, EveryPrefixOfRealScenarios) {
  const std::string paper = read(std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/paper-12x12.toml");
  ASSERT_FALSE(paper.empty());
  for (const std::string& text : {paper, std::string(kMetric)}) {
    int loaded = 0;
    for (std::size_t n = 0; n <= text.size(); ++n) {
      if (try_load(text.substr(0, n)) == Outcome::Loaded) ++loaded;
    }
    EXPECT_GT(loaded, 0);  // at least the whole file
  }
  // The same for a MovingAI map.
  const std::string map = "type octile\nheight 3\nwidth 4\nmap\n.GS@\nTW.O\n....\n";
  for (std::size_t n = 0; n <= map.size(); ++n) {
    try {
      parse_movingai(map.substr(0, n), "p.map");
    } catch (const InputError&) {
    }
    try_load(map.substr(0, n));
  }
}

TEST(Robustness, RandomBytesAndMutations) {
  Rng rng(20240601, "robustness");
  const std::string paper = read(std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/paper-12x12.toml");
  const std::string alphabet = "[]{}=\".,#'\n -_0123456789eE+abcdfilmnoprstuxyz@T\\";
  for (int i = 0; i < 3000; ++i) {
    std::string text;
    const std::size_t n = rng.below(400);
    for (std::size_t k = 0; k < n; ++k) {
      text += i % 2 == 0 ? static_cast<char>(rng.below(256)) : alphabet[rng.below(alphabet.size())];
    }
    try_load(text);
    try {
      parse_movingai(text, "r.map");
    } catch (const InputError&) {
    }
  }
  // Mutations of a valid scenario: flipped, deleted and inserted bytes.
  for (const std::string& base : {paper, std::string(kMetric)}) {
    for (int i = 0; i < 1500; ++i) {
      std::string text = base;
      const int edits = 1 + static_cast<int>(rng.below(4));
      for (int e = 0; e < edits && !text.empty(); ++e) {
        const std::size_t at = rng.below(text.size());
        switch (rng.below(3)) {
          case 0:
            text[at] = alphabet[rng.below(alphabet.size())];
            break;
          case 1:
            text.erase(at, 1);
            break;
          default:
            text.insert(at, 1, alphabet[rng.below(alphabet.size())]);
        }
      }
      try_load(text);
    }
  }
}

TEST(Robustness, HugeNumbers) {
  const std::string map = "[field]\nmap = \"\"\"\n#1.#\n\"\"\"\n";
  expect_error("seed = 99999999999999999999\n" + map, "invalid TOML");
  expect_error("seed = -1\n" + map, "seed: expected >= 0, got -1");
  expect_error(map + "[robots]\ncount = 9223372036854775807\n",
               "robots.count: expected an integer in [1, 1024], got 9223372036854775807");
  expect_error(map + "[learner]\nepisodes = 9223372036854775807\n",
               "learner.episodes: expected at most 2147483647");
  expect_error(map + "[sensing]\nradius = 1e308\n", "sensing.radius: expected an integer");
  expect_error("[field]\ncell_size = 1e-300\nboundary = [[0,0],[1,0],[0,1]]\n",
               "fuzz.toml:2:13: field.cell_size: expected at most 4096 cells per side");
  expect_error("[field]\nboundary = [[0,0],[1e308,0],[0,1e308]]\n",
               "field.boundary: expected at most 4096 cells per side");
  expect_error("[field]\nboundary = [[-1e308,-1e308],[1e308,-1e308],[0,1e308]]\n",
               "field.boundary: expected at most 4096 cells per side");
  expect_error(
      "[field]\nboundary = [[0,0],[10,0],[0,10]]\n[[field.obstacle]]\n"
      "circle = {center = [1, 1], radius = 1e308}\n",
      "field.obstacle[0].circle");
  expect_error(map + "[robots]\nradius = 1e308\n", "robots.radius: expected a robot no larger");
  expect_error("[field.random]\ncols = 5\nrows = 5\nobstacles = 99999999999\n",
               "field.random.obstacles: expected an integer in [0, 16777216]");
}

TEST(Robustness, NanAndInfinityEverywhere) {
  const std::string map = "[field]\nmap = \"\"\"\n#1.#\n\"\"\"\n";
  const std::vector<std::pair<std::string, std::string>> keys = {
      {"robots", "radius"},   {"robots", "max_speed"}, {"robots", "max_accel"},
      {"reward", "new_cell"}, {"reward", "revisit"},   {"learner", "alpha"},
      {"learner", "gamma"},   {"learner", "epsilon"},  {"learner", "decay"},
      {"physics", "dt"}};
  for (const auto& [table, key] : keys) {
    for (const char* v : {"nan", "inf", "-inf", "+nan"}) {
      expect_error(map + "[" + table + "]\n" + key + " = " + v + "\n", table + "." + key);
    }
  }
  expect_error("[field]\ncell_size = nan\nmap = \".\"\n", "field.cell_size: expected a finite");
  expect_error("[field]\nboundary = [[0,0],[inf,0],[0,1]]\n",
               "field.boundary[1]: expected a finite number, got inf");
  expect_error("[field]\nboundary = [[0,0],[nan,0],[0,1]]\n",
               "field.boundary[1]: expected a finite number, got nan");
  expect_error(
      "[field]\nboundary = [[0,0],[9,0],[0,9]]\n[[field.obstacle]]\n"
      "circle = {center = [1, nan], radius = 1}\n",
      "field.obstacle[0].circle.center: expected a finite number");
}

TEST(Robustness, DeepNesting) {
  // toml++ stops arrays and inline tables at 256 levels; dotted keys it would build (and destroy)
  // recursively, so they are refused before parsing.
  expect_error("a = " + std::string(100000, '['), "nested more than 64 levels deep");
  expect_error("a = " + std::string(100, '[') + std::string(100, ']') + "\n",
               "fuzz.toml:1:69: a value nested more than 64 levels deep");
  std::string dotted = "a";
  for (int i = 0; i < 100000; ++i) dotted += ".b";
  expect_error(dotted + " = 1\n", "fuzz.toml:1:128: a key nested more than 64 levels deep");
  expect_error("[" + dotted + "]\n", "a key nested more than 64 levels deep");
  expect_error("[[" + dotted + "]]\n", "a key nested more than 64 levels deep");
  std::string inline_tables = "a = ";
  for (int i = 0; i < 100000; ++i) inline_tables += "{b=";
  expect_error(inline_tables + "1", "nested more than 64 levels deep");
  std::string inline_keys = "a = {";
  for (int i = 0; i < 100000; ++i) inline_keys += "b.";
  expect_error(inline_keys + "c = 1}\n", "a key nested more than 64 levels deep");
  // Dots inside strings, comments and numbers are not key parts.
  std::string quoted = "name = \"" + std::string(1000, '.') + "\"\n# " + std::string(1000, '.') +
                       "\ndescription = '''\n" + std::string(1000, '.') + "'''\n";
  std::string message;
  EXPECT_EQ(try_load(quoted + "[field]\nmap = \"1.\"\n", &message), Outcome::Loaded) << message;
  // Moderate dotted keys still reach the schema, not a nesting error.
  expect_error("robots.count.x.y = 1\n[field]\nmap = \"1\"\n",
               "fuzz.toml:1:8: robots.count: expected an integer, got table");
  expect_error("robots.x.y.z = 1\n", "fuzz.toml:1:8: robots.x: unknown key");
}

TEST(Robustness, EnormousArraysAndMaps) {
  // A boundary of 10^6 points is refused quickly (the simplicity check is quadratic).
  std::string boundary = "[field]\nboundary = [";
  for (int i = 0; i < 1000000; ++i) {
    boundary += '[';
    boundary += std::to_string(i % 1000);
    boundary += ",1],";
  }
  boundary += "]\n";
  expect_error(boundary,
               "fuzz.toml:2:12: field.boundary: expected at most 4096 vertices, got "
               "1000000",
               30.0);
  // 10^4 x 10^4 map cells: 100 MB of text, refused before parsing.
  const std::string row(10000, '.');
  std::string map = "[field]\nmap = \"\"\"\n";
  map.reserve(10001u * 10000u + 64);
  for (int i = 0; i < 10000; ++i) map += row + "\n";
  map += "\"\"\"\n";
  expect_error(map, "fuzz.toml: the scenario is larger than 16 MiB");
  // A map within the byte limit but with too many rows.
  std::string tall = "[field]\nmap = \"\"\"\n";
  for (int i = 0; i < 5000; ++i) tall += ".\n";
  tall += "\"\"\"\n";
  expect_error(tall,
               "fuzz.toml:2:7: field.map: expected at most 4096 rows and columns, got 5000 "
               "rows of 1");
  // Many obstacles: the total vertex limit.
  std::string squares =
      "[field]\ncell_size = 1\nboundary = [[0,0],[1000,0],[1000,1000],[0,1000]]\n";
  for (int i = 0; i < 6000; ++i) {
    const int x = 1 + (i % 90) * 10;
    const int y = 1 + (i / 90) * 10;
    squares += "[[field.obstacle]]\npolygon = [";
    for (const auto& [px, py] : {std::pair{x, y}, std::pair{x + 1, y}, std::pair{x, y + 1}}) {
      squares += '[';
      squares += std::to_string(px);
      squares += ',';
      squares += std::to_string(py);
      squares += "],";
    }
    squares += "]\n";
  }
  expect_error(squares, "expected at most 16384 vertices in all polygons of the field together",
               30.0);
  // A huge random field loads within the limits, and fast enough.
  std::string big_message;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(try_load("[field.random]\ncols = 1024\nrows = 1024\nobstacles = 20000\n"
                     "[robots]\ncount = 50\nmin_separation = 5\n",
                     &big_message),
            Outcome::Loaded)
      << big_message;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  // Many starts.
  std::string starts = "[field.random]\ncols = 100\nrows = 100\n[robots]\nstarts = [";
  for (int i = 0; i < 2000; ++i) starts += "[1,1],";
  starts += "]\n";
  expect_error(starts, "robots.starts: expected at most 1024 starts, got 2000");
}

}  // namespace
}  // namespace fieldcov::core
