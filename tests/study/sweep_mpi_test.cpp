// `mpirun --oversubscribe -np 3 fieldcov sweep ...` through the built binary: results.csv
// byte-identical to `--jobs 1` on (a reduced copy of) the example sweep (more MPI tests, a few
// seconds each for mpirun's start-up, in sweep_mpi_slow_test.cpp). Skipped with a reason when fieldcov was built without MPI or mpirun is missing.
// Run as root (CI), so OMPI_ALLOW_RUN_AS_ROOT and its confirmation are set for mpirun.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "study/mpi_sweep.h"
#include "study/sweep_engine.h"
#include "support/cli.h"
#include "support/spawn.h"
#include "mpi_support.h"

namespace fieldcov::study {
namespace {

namespace fs = std::filesystem;
using testing::lines;
using testing::quote;
using testing::slurp;
using testing::spit;
using testing::TestDir;

TEST(MpiSweep, ThreeRanksGiveTheResultsOfOneJob) {
  FIELDCOV_SKIP_WITHOUT_MPI();
  const TestDir dir;
  const std::string file = testing::reduced_example(dir);
  const testing::Shell one = testing::shell(
      dir, quote(testing::kBinary) + " sweep " + quote(file) + " --jobs 1 --quiet --out one");
  ASSERT_EQ(one.status, 0) << one.err;
  const testing::Shell mpi = testing::mpirun(dir, 3, "sweep " + quote(file) + " --out mpi");
  ASSERT_EQ(mpi.status, 0) << mpi.err;
  const std::string results = slurp(dir / "one" / "results.csv");
  EXPECT_EQ(lines(results).size(), 1u + 24u);
  EXPECT_EQ(slurp(dir / "mpi" / "results.csv"), results);
  EXPECT_TRUE(testing::run_complete(dir / "mpi"));
  // Rank 0 printed the summary once, naming the ranks; the workers computed trials too.
  EXPECT_NE(mpi.out.find("24 trials (24 computed, 0 reused)"), std::string::npos) << mpi.out;
  EXPECT_NE(mpi.out.find("with 3 MPI ranks x 1 job;"), std::string::npos) << mpi.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(mpi.out, m, std::regex("by the other ranks ([0-9]+);"))) << mpi.out;
  EXPECT_GT(std::stoi(m[1]), 0) << mpi.out;
  EXPECT_EQ(mpi.out.find("# Sweep robots-delta"), mpi.out.rfind("# Sweep robots-delta"))
      << "rank 0 alone prints the table";
  EXPECT_NE(mpi.out.find("# Sweep robots-delta"), std::string::npos) << mpi.out;
}

}  // namespace
}  // namespace fieldcov::study
