// Input files are read with a bound, and what is not a regular file (a folder, a FIFO, a device
// such as /dev/zero) is refused before it is opened: no read blocks or runs forever.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "core/io.h"
#include "core/movingai.h"
#include "support/expect.h"
#include "support/input_error.h"
#include "support/tmpdir.h"

namespace fieldcov::core {
namespace {

namespace fs = std::filesystem;
using testing::input_error;
using testing::spit;

TEST(BoundedInput, RefusesWhatIsNotARegularFile) {
  const testing::TestDir dir;
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {std::string("/dev/zero"), fifo}) {
    EXPECT_HAS(input_error([&] { read_file_bounded(path, 1000, "policy"); }),
               path + ": cannot read the policy: it is not a regular file");
    EXPECT_HAS(input_error([&] { read_file_head(path, 10, "policy"); }), "not a regular file");
  }
  EXPECT_HAS(input_error([&] { read_file_bounded(dir.path().string(), 1000, "sweep file"); }),
             "cannot read the sweep file: it is a directory");
  EXPECT_HAS(input_error([&] { read_file_bounded((dir / "none").string(), 1000, "actions"); }),
             "cannot read the actions: no such file");
  EXPECT_HAS(input_error([&] { read_input_file(fifo, "scenario"); }), "not a regular file");
}

TEST(BoundedInput, RefusesAFileOverTheBound) {
  const testing::TestDir dir;
  const std::string path = spit(dir / "big.csv", std::string(2048, 'x'));
  EXPECT_HAS(input_error([&] { read_file_bounded(path, 1024, "actions"); }),
             "big.csv: cannot read the actions: larger than 1 KiB");
  EXPECT_EQ(read_file_bounded(path, 2048, "actions").size(), 2048u);
  EXPECT_EQ(read_file_head(path, 10, "actions"), std::string(10, 'x'));
  EXPECT_EQ(byte_count_text(16u << 20), "16 MiB");
  EXPECT_EQ(byte_count_text(100), "100 bytes");
}

}  // namespace
}  // namespace fieldcov::core
