#pragma once
// Running the built `fieldcov` binary from tests (each in its own TestDir, support/tmpdir.h),
// stdout and stderr captured, and the one-line bad-input contract checked.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/tmpdir.h"

namespace fieldcov::testing {

namespace fs = std::filesystem;

/// The binary under test and the bundled paper scenario (absolute paths from the build).
inline const std::string kBinary = FIELDCOV_BINARY;
inline const std::string kPaper = std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/paper-12x12.toml";

/// `s` quoted for the shell.
inline std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// `a` followed by `b`: an argument list with more arguments.
inline std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// `args` as one shell command line, each argument quoted (for run()).
inline std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args) {
    if (!s.empty()) s += ' ';
    s += quote(a);
  }
  return s;
}

/// `args` followed by `more`, as one shell command line.
inline std::string joined(const std::vector<std::string>& args,
                          const std::vector<std::string>& more) {
  return joined(with(args, more));
}

/// A JSON file (summary.json, ...), parsed; a missing file fails the test (see slurp) and throws.
inline nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

/// The lines of `text`, without their line ends.
inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/// The comma-separated fields of one CSV row (no quoting), trailing empty fields kept.
inline std::vector<std::string> fields(const std::string& row) {
  std::vector<std::string> out(1);
  for (char c : row) {
    if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

/// Exit status and output of one run.
struct Result {
  int status = -1;
  std::string out, err;
};

/// Runs `fieldcov ARGS` (ARGS already quoted where needed) in `cwd`, capturing stdout and stderr
/// into `dir`. `cwd` defaults to `dir`, so that whatever a command writes to its default place
/// (runs/..., sweeps/...) lands in the test's folder and goes with it.
inline Result run(const fs::path& dir, const std::string& args, const fs::path& cwd = {}) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = "cd " + quote(cwd.empty() ? dir : cwd) + " && " + quote(kBinary) + " " +
                          args + " >" + quote(out) + " 2>" + quote(err);
  const int raw = std::system(cmd.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// `fieldcov eval` of the paper scenario with `args` into `dir/name`, which must exit 0; its
/// summary.json.
inline nlohmann::json eval_summary(const fs::path& dir, const std::string& name,
                                   const std::string& args) {
  const Result r = run(dir, "eval " + quote(kPaper) + " " + args + " --out " + quote(dir / name));
  EXPECT_EQ(r.status, 0) << r.err;
  return read_json(dir / name / "summary.json");
}

/// Exit status 2 and exactly one line on stderr, starting "fieldcov: " and containing every one
/// of `needles`.
inline void expect_bad_input(const Result& r, std::initializer_list<std::string> needles) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("fieldcov: ", 0), 0u) << r.err;
  for (const std::string& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << r.err;
}

}  // namespace fieldcov::testing
