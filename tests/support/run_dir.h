#pragma once
// Run folders in CLI tests (core/run_dir.h): run.json against the folder's files, and a quick
// eval into a folder.
#include <filesystem>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io.h"
#include "support/cli.h"

namespace fieldcov::testing {

/// run.json lists exactly the folder's files (run.json and the lock aside), each with its size
/// and digest.
inline void expect_manifest_matches(const fs::path& out) {
  const nlohmann::json m = read_json(out / "run.json");
  EXPECT_EQ(m["status"], "complete");
  std::map<std::string, std::string> files = files_of(out);
  files.erase("run.json");
  files.erase(".fieldcov.lock");
  ASSERT_EQ(m["files"].size(), files.size()) << m.dump(2);
  for (const auto& [name, bytes] : files) {
    ASSERT_TRUE(m["files"].contains(name)) << name;
    EXPECT_EQ(m["files"][name]["bytes"], bytes.size()) << name;
    EXPECT_EQ(m["files"][name]["digest"], core::digest_hex(bytes)) << name;
  }
}

/// `eval` of the random policy (2 episodes, `seed`) on the paper field into `out`.
inline std::string eval_args(const fs::path& out, int seed, const std::string& extra = "") {
  return "eval " + quote(kPaper) + " --policy random --episodes 2 --seed " + std::to_string(seed) +
         " --out " + quote(out) + " --quiet " + extra;
}

}  // namespace fieldcov::testing
