#pragma once
// Running the built binary under mpirun from the study tests, and the reduced example sweep.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "study/mpi_sweep.h"
#include "support/cli.h"

namespace fieldcov::testing {

/// Skips the test, with the reason, unless fieldcov was built with MPI and mpirun is on PATH.
#define FIELDCOV_SKIP_WITHOUT_MPI()                                                            \
  do {                                                                                         \
    if (!::fieldcov::study::mpi_built())                                                       \
      GTEST_SKIP() << "fieldcov was built without MPI (FIELDCOV_MPI=OFF, or no MPI library "   \
                      "found: Debian libopenmpi-dev openmpi-bin)";                             \
    if (std::system("command -v mpirun >/dev/null 2>&1") != 0)                                 \
      GTEST_SKIP() << "mpirun is not on PATH (Debian: openmpi-bin)";                           \
  } while (false)

/// Exit status and output of a shell command.
struct Shell {
  int status = -1;
  std::string out, err;
};

/// Runs `command` with sh in `dir`, stdout and stderr captured in files there.
inline Shell shell(const fs::path& dir, const std::string& command) {
  const fs::path out = dir / "sh-stdout.txt", err = dir / "sh-stderr.txt";
  const std::string cmd =
      "cd " + quote(dir) + " && " + command + " >" + quote(out) + " 2>" + quote(err);
  const int raw = std::system(cmd.c_str());
  Shell r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// `mpirun --oversubscribe -np N fieldcov ARGS` (as root too: CI runs as root), ranks not bound
/// to cores (more ranks than cores here).
inline std::string mpirun_command(int ranks, const std::string& args) {
  return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe "
         "--bind-to none -np " +
         std::to_string(ranks) + " " + quote(kBinary) + " " + args;
}

inline Shell mpirun(const fs::path& dir, int ranks, const std::string& args) {
  return shell(dir, mpirun_command(ranks, args));
}

/// study/examples/robots-delta.toml with its scenario path made absolute, 1 seed and 100
/// training episodes (24 trials, about a second): written to dir/robots-delta.toml.
inline std::string reduced_example(const fs::path& dir) {
  std::string text =
      slurp(fs::path(FIELDCOV_SOURCE_DIR) / "study" / "examples" / "robots-delta.toml");
  const std::string scenario =
      (fs::path(FIELDCOV_SOURCE_DIR) / "scenarios" / "paper-12x12.toml").string();
  text = std::regex_replace(text, std::regex("scenario = \"[^\"]*\""), "scenario = \"" + scenario + "\"");
  text = std::regex_replace(text, std::regex("seeds = 5"), "seeds = 1");
  text = std::regex_replace(text, std::regex("\"learner.episodes\" = 1000"),
                            "\"learner.episodes\" = 100");
  EXPECT_NE(text.find("seeds = 1"), std::string::npos);
  EXPECT_NE(text.find("\"learner.episodes\" = 100 "), std::string::npos);
  return spit(dir / "robots-delta.toml", text);
}

}  // namespace fieldcov::testing
