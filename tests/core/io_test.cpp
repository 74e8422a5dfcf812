// core::write_file_atomic_stream: the bytes a producer gives, in any pieces, end up in the file
// exactly as write_file_atomic writes them; a failure (a folder that is a file, a producer that
// throws, a write the file system refuses) leaves no temporary file and no part of the new file.
// core::read_file and core::digest_file: a whole file's bytes, and its size and digest read
// through a buffer.
#include "core/io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "support/file_limit.h"
#include "support/input_error.h"
#include "support/tmpdir.h"

namespace fieldcov::core {
namespace {

namespace fs = std::filesystem;
using testing::files_of;
using testing::slurp;
using testing::spit;

std::string some_bytes(std::size_t n) {
  std::string s(n, '\0');
  for (std::size_t i = 0; i < n; ++i) s[i] = static_cast<char>((i * 131 + i / 7) & 0xff);
  return s;
}

// The message of the std::runtime_error `f` throws ("" when it throws none).
template <class F>
std::string runtime_error_of(F&& f) {
  return testing::error_of<std::runtime_error>(f);
}

TEST(WriteFileAtomicStream, PiecesOfAnySizeGiveWriteFileAtomicsBytes) {
  const testing::TestDir dir;
  const std::string bytes = some_bytes(300000);
  write_file_atomic((dir / "whole.bin").string(), bytes);
  for (const std::size_t piece :
       {std::size_t{1}, std::size_t{7}, std::size_t{4096}, std::size_t{1} << 20}) {
    const std::string name = "pieces-" + std::to_string(piece) + ".bin";
    write_file_atomic_stream((dir / "sub" / name).string(), [&](const ByteSink& sink) {
      for (std::size_t at = 0; at < bytes.size(); at += piece)
        sink(bytes.data() + at, std::min(piece, bytes.size() - at));
    });
    EXPECT_EQ(slurp(dir / "sub" / name), bytes) << piece;
  }
  EXPECT_EQ(slurp(dir / "whole.bin"), bytes);
  write_file_atomic_stream((dir / "empty.bin").string(), [](const ByteSink&) {});
  EXPECT_EQ(slurp(dir / "empty.bin"), "");
  EXPECT_EQ(files_of(dir).size(), 6u) << "no temporary file left";
}

TEST(WriteFileAtomicStream, AFolderThatIsAFileIsRefusedAndNothingIsWritten) {
  const testing::TestDir dir;
  spit(dir / "plain", "a file, not a folder");
  const std::string err = runtime_error_of([&] {
    write_file_atomic_stream((dir / "plain" / "out.bin").string(),
                             [](const ByteSink& sink) { sink("x", 1); });
  });
  EXPECT_NE(err.find("cannot create folder"), std::string::npos) << err;
  EXPECT_NE(err.find("plain"), std::string::npos) << err;
  EXPECT_EQ(files_of(dir).size(), 1u);
}

TEST(WriteFileAtomicStream, AProducerThatThrowsLeavesTheOldFileAndNoTemporary) {
  const testing::TestDir dir;
  const std::string path = spit(dir / "out.bin", "the old file");
  const std::string bytes = some_bytes(200000);
  try {
    write_file_atomic_stream(path, [&](const ByteSink& sink) {
      sink(bytes.data(), bytes.size());
      throw std::logic_error("the producer failed");
    });
    FAIL() << "no exception";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "the producer failed");  // the producer's own exception
  }
  const auto files = files_of(dir);
  ASSERT_EQ(files.size(), 1u) << files.rbegin()->first;
  EXPECT_EQ(files.at("out.bin"), "the old file");
}

// A write the file system refuses (here: past RLIMIT_FSIZE, with SIGXFSZ ignored, so write()
// fails with EFBIG) throws "cannot write <temporary>" and removes the temporary file.
TEST(WriteFileAtomicStream, ARefusedWriteThrowsAndRemovesTheTemporary) {
  const testing::TestDir dir;
  const std::string path = spit(dir / "out.bin", "the old file");
  const std::string bytes = some_bytes(1 << 20);
  std::string err;
  {
    const testing::FileSizeLimit limit(64 << 10);
    if (!limit.active()) GTEST_SKIP() << "file size limit already below 4 MiB";
    err = runtime_error_of([&] {
      write_file_atomic_stream(path, [&](const ByteSink& sink) {
        for (std::size_t at = 0; at < bytes.size(); at += 4096) sink(bytes.data() + at, 4096);
      });
    });
  }
  EXPECT_NE(err.find("cannot write "), std::string::npos) << err;
  EXPECT_NE(err.find(".out.bin.fieldcov-"), std::string::npos) << err;
  const auto files = files_of(dir);
  ASSERT_EQ(files.size(), 1u) << files.rbegin()->first;
  EXPECT_EQ(files.at("out.bin"), "the old file");
}

TEST(Digest64, PiecesGiveTheDigestOfTheWhole) {
  const std::string bytes = some_bytes(100000);
  for (const std::size_t piece : {std::size_t{1}, std::size_t{7}, std::size_t{4096}}) {
    Digest64 d;
    for (std::size_t at = 0; at < bytes.size(); at += piece) {
      d.add(bytes.data() + at, std::min(piece, bytes.size() - at));
    }
    EXPECT_EQ(d.value(), digest64(bytes)) << piece;
  }
  EXPECT_EQ(Digest64().value(), digest64(""));
  Digest64 one;
  one.add("a", 1);
  EXPECT_NE(one.value(), digest64(""));
}

TEST(ReadFile, WholeFilesOfAnySizeAndProcFilesThatStateNoSize) {
  const testing::TestDir dir;
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{65536},
                              std::size_t{(1 << 20) + 3}, std::size_t{3} << 20}) {
    const std::string bytes = some_bytes(n);
    std::string name = "f";  // not "f" + ...: GCC 12 -Wrestrict false positive when inlined
    name += std::to_string(n);
    const std::string path = spit(dir / name, bytes);
    EXPECT_EQ(read_file(path, "test"), bytes) << n;
    const FileDigest d = digest_file(path, "test");
    EXPECT_EQ(d.bytes, n);
    EXPECT_EQ(d.hex, digest_hex(bytes)) << n;
  }
  // /proc files have size 0 but hold bytes: read to their end all the same.
  EXPECT_NE(read_file("/proc/self/status", "status").find("VmRSS"), std::string::npos);
  EXPECT_GT(digest_file("/proc/self/status", "status").bytes, 0u);
  for (const auto& f : {std::function<void()>([] { read_file("/nonexistent/x", "test"); }),
                        std::function<void()>([] { digest_file("/nonexistent/x", "test"); })}) {
    try {
      f();
      ADD_FAILURE() << "no exception";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("/nonexistent/x"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("cannot open test file"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace fieldcov::core
