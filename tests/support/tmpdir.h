#pragma once
// A folder of its own for each test, and whole-file reading and writing, for every test that
// touches the file system (support/cli.h adds running the binary on top).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace fieldcov::testing {

namespace fs = std::filesystem;

/// A fresh, empty folder for the running test, removed when the guard goes out of scope. It is
/// kept (and its path printed) when the test has failed by then, so its files can be inspected.
/// The name holds the test's suite and name and the process id: tests run side by side under
/// ctest -j, and the same test may run in two build folders at once.
class TestDir {
 public:
  TestDir() : path_(fresh_path()) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TestDir() {
    if (path_.empty()) return;  // moved from
    if (::testing::Test::HasFailure()) {
      std::fprintf(stderr, "[ kept     ] %s\n", path_.c_str());
      return;
    }
    std::error_code ignored;  // a destructor must not throw; a leftover folder is harmless
    fs::remove_all(path_, ignored);
  }
  TestDir(TestDir&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }
  TestDir(const TestDir&) = delete;
  TestDir& operator=(const TestDir&) = delete;
  TestDir& operator=(TestDir&&) = delete;

  const fs::path& path() const { return path_; }
  operator const fs::path&() const { return path_; }  // NOLINT: a TestDir is used as its path
  fs::path operator/(const fs::path& p) const { return path_ / p; }

 private:
  static fs::path fresh_path() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "fieldcov-" + std::string(info ? info->test_suite_name() : "none") + "-" +
                       (info ? info->name() : "none") + "-" + std::to_string(::getpid());
    // Parameterised tests are named "Prefix/Suite.Name/3": one folder, not nested ones.
    for (char& c : name)
      if (c == '/') c = '_';
    return fs::path(::testing::TempDir()) / name;
  }

  fs::path path_;
};

/// A whole file. A file that cannot be read fails the test (and gives ""), so that comparing two
/// missing files never passes as "equal".
inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) {
    ADD_FAILURE() << "cannot read " << p;
    return "";
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Every regular file below the folder `dir` (by its '/'-separated path in it) with its bytes.
inline std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out[e.path().lexically_relative(dir).generic_string()] = slurp(e.path());
  }
  return out;
}

/// Writes `text` to the file `p`, creating its folder; returns the path as a string.
inline std::string spit(const fs::path& p, const std::string& text) {
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) ADD_FAILURE() << "cannot write " << p;
  return p.string();
}

/// A fresh test folder holding the bundled paper scenario as `paper.toml`, the scenario the test
/// sweep files name.
inline TestDir paper_test_dir() {
  TestDir dir;
  fs::copy_file(fs::path(FIELDCOV_SOURCE_DIR) / "scenarios" / "paper-12x12.toml",
                dir / "paper.toml");
  return dir;
}

}  // namespace fieldcov::testing
