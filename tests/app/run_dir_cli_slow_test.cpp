// Concurrent writers into one run folder (core/run_dir.h) through the built binary: 16 pairs of
// `fieldcov eval` started together never mix runs and never fail spuriously. Slow: 32 processes.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.h"
#include "support/expect.h"
#include "support/run_dir.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::eval_args;
using testing::expect_manifest_matches;
using testing::quote;
using testing::read_json;
using testing::slurp;
using testing::TestDir;

TEST(RunDirCli, ConcurrentWritersNeverMixRunsAndNeverFailSpuriously) {
  const TestDir dir;
  int locked = 0, refused = 0;
  for (int pair = 0; pair < 16; ++pair) {
    const std::string n = std::to_string(pair);
    const fs::path out = dir / ("run" + n), a = dir / ("a" + n), b = dir / ("b" + n);
    fs::create_directories(a);
    fs::create_directories(b);
    // Both started together (the second a little later on odd pairs), each exit status saved.
    auto one = [&](const fs::path& d, int seed) {
      return "(cd " + quote(d) + " && " + quote(testing::kBinary) + " " + eval_args(out, seed) +
             " >out 2>err; echo $? >rc)";
    };
    const std::string cmd = one(a, 1) + " & " + (pair % 2 ? "sleep 0.01; " : "") + one(b, 2) +
                            " & wait";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const int rc_a = std::stoi(slurp(a / "rc")), rc_b = std::stoi(slurp(b / "rc"));
    ASSERT_EQ(rc_a + rc_b, 2) << "exactly one wins, the other exits 2: " << rc_a << " " << rc_b
                              << "\n" << slurp(a / "err") << slurp(b / "err");
    const std::string loser_err = slurp((rc_a == 2 ? a : b) / "err");
    EXPECT_EQ(std::count(loser_err.begin(), loser_err.end(), '\n'), 1) << loser_err;
    if (loser_err.find("another fieldcov run is writing into this folder (pid ") !=
        std::string::npos) {
      EXPECT_HAS(loser_err, "eval ");
      ++locked;
    } else {
      EXPECT_HAS(loser_err, "holds a complete `eval` run");
      ++refused;
    }
    // The folder holds the winner's run alone.
    const int winner_seed = rc_a == 0 ? 1 : 2;
    EXPECT_EQ(read_json(out / "summary.json")["seed"], winner_seed);
    const json m = read_json(out / "run.json");
    EXPECT_NE(std::find(m["args"].begin(), m["args"].end(), std::to_string(winner_seed)),
              m["args"].end());
    expect_manifest_matches(out);
  }
  std::printf("16 pairs: %d refused by the lock, %d by the finished run\n", locked, refused);
}

}  // namespace
}  // namespace fieldcov::app
