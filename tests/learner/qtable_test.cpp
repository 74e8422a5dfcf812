#include "learner/qtable.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <zlib.h>

#include "core/io.h"
#include "support/file_limit.h"
#include "support/tmpdir.h"

namespace fieldcov::learner {
namespace {

QTable<1, 4> small_table() {
  QTable<1, 4> t(2);
  for (std::uint64_t k : {42ull, 7ull, 1000ull}) {
    auto& row = *t.find_or_insert({{k}});
    for (int a = 0; a < 4; ++a) row[a] = static_cast<double>(k) * 0.5 - a;
  }
  return t;
}

// Rewrites the CRC trailer so a deliberately edited header reaches its own check.
void fix_crc(std::string& bytes) {
  const uLong c = crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(bytes.data()),
                        static_cast<uInt>(bytes.size() - 4));
  const std::uint32_t v = static_cast<std::uint32_t>(c);
  std::memcpy(bytes.data() + bytes.size() - 4, &v, 4);
}

void set_u32(std::string& bytes, std::size_t at, std::uint32_t v) {
  std::memcpy(bytes.data() + at, &v, 4);
}

std::string load_error(const std::string& bytes) {
  try {
    load_qtable_bytes(bytes, "policy.bin");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(QTable, UnseenStatesAreZeroRows) {
  QTable<1, 4> t(2);
  auto* r = t.find_or_insert({{5}});
  for (int a = 0; a < 4; ++a) EXPECT_EQ((*r)[a], 0.0);
  EXPECT_EQ(t.find_or_insert({{5}}), r);
  EXPECT_EQ(t.states(), 1u);
  EXPECT_FALSE(t.contains({{6}}));
  EXPECT_EQ((*t.find({{6}}))[3], 0.0);  // the shared zero row
  EXPECT_EQ(t.states(), 1u);
}

TEST(QTable, ValuesSurviveGrowthAndCopies) {
  QTable<1, 4> t(2);
  const std::size_t capacity = t.capacity();
  for (std::uint64_t k = 0; k < 100000; ++k)
    (*t.find_or_insert({{k}}))[k % 4] = static_cast<double>(k);
  EXPECT_GT(t.capacity(), capacity);
  for (std::uint64_t k = 0; k < 100000; k += 997)
    EXPECT_EQ((*t.find({{k}}))[k % 4], static_cast<double>(k));
  QTable<1, 4> copy = t;
  EXPECT_EQ((*copy.find({{99999}}))[3], 99999.0);
  // Large tables live on huge-page allocations; the bytes per state stay near slot size.
  EXPECT_LT(t.bytes_per_state(), 2.5 * (8 + 32 + 1));
}

TEST(QTableFile, RoundTripDelta2) {
  const AnyQTable t = small_table();
  const std::string bytes = serialize_qtable(t);
  QTableInfo info;
  const AnyQTable back = load_qtable_bytes(bytes, "mem", &info);
  EXPECT_EQ(info.delta, 2);
  EXPECT_EQ(info.window_side, 5);
  EXPECT_EQ(info.cell_types, 6);
  EXPECT_EQ(info.actions, 4);
  EXPECT_EQ(info.key_words, 1);
  EXPECT_EQ(info.entries, 3u);
  const auto& q = std::get<QTable<1, 4>>(back);
  EXPECT_EQ((*q.find({{1000}}))[2], 498.0);
  EXPECT_EQ(serialize_qtable(back), bytes);  // sorted keys: a canonical file
}

TEST(QTableFile, RoundTripDelta3EightActionsThroughAFile) {
  QTable<2, 8> t(3);
  (*t.find_or_insert({{3, 9}}))[7] = -1.25;
  (*t.find_or_insert({{1, 2}}))[0] = 0.5;
  const testing::TestDir dir;
  const std::string path = (dir / "qtable.bin").string();
  save_qtable(AnyQTable(std::move(t)), path);
  const AnyQTable back = load_qtable(path);
  const auto& q = std::get<QTable<2, 8>>(back);
  EXPECT_EQ(q.actions(), 8);
  EXPECT_EQ((*q.find({{3, 9}}))[7], -1.25);
  EXPECT_EQ((*q.find({{1, 2}}))[0], 0.5);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(QTableFile, MissingFile) {
  try {
    load_qtable("/nonexistent/qtable.bin");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/qtable.bin"), std::string::npos);
  }
}

TEST(QTableFile, TruncatedFile) {
  const std::string bytes = serialize_qtable(small_table());
  EXPECT_NE(load_error(bytes.substr(0, 20)).find("truncated"), std::string::npos);
  EXPECT_NE(load_error(bytes.substr(0, bytes.size() - 9)).find("qtable.header.entries"),
            std::string::npos);
}

TEST(QTableFile, FlippedByteFailsTheChecksum) {
  std::string bytes = serialize_qtable(small_table());
  bytes[60] ^= 0x10;
  const std::string err = load_error(bytes);
  EXPECT_NE(err.find("policy.bin"), std::string::npos);
  EXPECT_NE(err.find("qtable.checksum"), std::string::npos);
}

TEST(QTableFile, NotAQTable) {
  std::string bytes(100, 'x');
  EXPECT_NE(load_error(bytes).find("qtable.header.magic"), std::string::npos);
}

TEST(QTableFile, UnsupportedVersion) {
  std::string bytes = serialize_qtable(small_table());
  set_u32(bytes, 8, 99);
  fix_crc(bytes);
  EXPECT_NE(load_error(bytes).find("qtable.header.version"), std::string::npos);
}

TEST(QTableFile, MismatchedHeaderFields) {
  const std::string good = serialize_qtable(small_table());
  struct Case {
    std::size_t offset;
    std::uint32_t value;
    const char* key;
  } cases[] = {{12, 9, "qtable.header.delta"},      {16, 7, "qtable.header.window_side"},
               {20, 5, "qtable.header.cell_types"}, {24, 5, "qtable.header.actions"},
               {28, 2, "qtable.header.key_words"},  {32, 250, "qtable.header.state"}};
  for (const Case& c : cases) {
    std::string bytes = good;
    set_u32(bytes, c.offset, c.value);
    fix_crc(bytes);
    EXPECT_NE(load_error(bytes).find(c.key), std::string::npos) << c.key;
  }
}

// A claimed-direction table (design 3) round-trips; a direction digit beyond 0..4 is refused.
TEST(QTableFile, ClaimedDesignChecksItsDirectionDigit) {
  QTable<2, 4> t(2, StateDesign::ObservationClaimed);
  (*t.find_or_insert({{123, 4}}))[1] = 2.5;
  std::string bytes = serialize_qtable(AnyQTable(t));
  QTableInfo info;
  const AnyQTable back = load_qtable_bytes(bytes, "claimed.bin", &info);
  EXPECT_EQ(info.design, StateDesign::ObservationClaimed);
  EXPECT_EQ(info.key_words, 2);
  EXPECT_EQ(serialize_qtable(back), bytes);
  // Header (44 bytes), then the entry: window word, digit word, four values.
  std::uint64_t digit = 5;
  std::memcpy(bytes.data() + 44 + 8, &digit, 8);
  fix_crc(bytes);
  const std::string err = load_error(bytes);
  EXPECT_NE(err.find("entry[0].key"), std::string::npos) << err;
  EXPECT_NE(err.find("direction digit"), std::string::npos) << err;
}

TEST(QTableFile, UnsortedOrDuplicateKeys) {
  std::string bytes = serialize_qtable(small_table());
  // Entries start after the 44-byte header, 40 bytes each; swap the first two keys.
  std::string k0 = bytes.substr(44, 8), k1 = bytes.substr(84, 8);
  bytes.replace(44, 8, k1);
  bytes.replace(84, 8, k0);
  fix_crc(bytes);
  EXPECT_NE(load_error(bytes).find("increasing order"), std::string::npos);
}

TEST(QTableFile, OutOfRangeKeyAndNonFiniteValue) {
  std::string bytes = serialize_qtable(small_table());
  std::string big = bytes;
  const std::uint64_t huge = ~0ull;  // above 6^24: not a packed delta-2 window
  std::memcpy(big.data() + 44 + 80, &huge, 8);
  fix_crc(big);
  EXPECT_NE(load_error(big).find("out-of-range"), std::string::npos);
  std::string nan = bytes;
  const double v = std::nan("");
  std::memcpy(nan.data() + 44 + 8, &v, 8);
  fix_crc(nan);
  EXPECT_NE(load_error(nan).find("NaN"), std::string::npos);
}

// --- location tables know their field (format version 2); the file size against the header ---

using discretizer::CellClass;

discretizer::GridMap two_cells(CellClass second) {
  discretizer::GridMap map;
  map.cols = 2;
  map.rows = 1;
  map.cells = {CellClass::Free, second};
  return map;
}

std::uint32_t version_of(const std::string& bytes) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + 8, 4);
  return v;
}

AnyQTable location_table() {
  AnyQTable t = make_qtable(2, 4, StateDesign::Location);
  std::visit([](auto& q) { (*q.find_or_insert({{5}}))[1] = 2.5; }, t);
  return t;
}

TEST(QTableField, TheRasterHashSeesWhichCellsAreFree) {
  const FieldRaster a = field_raster(two_cells(CellClass::Free));
  EXPECT_EQ(a, field_raster(two_cells(CellClass::Free)));
  EXPECT_NE(a, field_raster(two_cells(CellClass::Obstacle)));
  EXPECT_EQ(a.cols, 2);
  EXPECT_EQ(a.rows, 1);
}

TEST(QTableField, ALocationTableRoundTripsItsFieldInFormatTwo) {
  AnyQTable t = location_table();
  const std::string plain = serialize_qtable(t);
  EXPECT_EQ(version_of(plain), 1u);  // without a field: the old bytes
  record_field(t, two_cells(CellClass::Obstacle));
  const std::string bytes = serialize_qtable(t);
  EXPECT_EQ(version_of(bytes), 2u);
  EXPECT_EQ(bytes.size(), plain.size() + 16);
  QTableInfo info;
  const AnyQTable back = load_qtable_bytes(bytes, "policy.bin", &info);
  ASSERT_TRUE(info.field.has_value());
  EXPECT_EQ(*info.field, field_raster(two_cells(CellClass::Obstacle)));
  EXPECT_EQ(table_field(back), info.field);
  EXPECT_EQ(serialize_qtable(back), bytes);
  EXPECT_EQ(table_states(back), 1u);
}

TEST(QTableField, ObservationTablesStayFormatOneWithoutAField) {
  AnyQTable t = make_qtable(2, 4);
  record_field(t, two_cells(CellClass::Free));  // ignored: observation keys are local
  EXPECT_FALSE(table_field(t).has_value());
  EXPECT_EQ(version_of(serialize_qtable(t)), 1u);
  // Format 2 is for location tables only.
  std::string bytes = serialize_qtable(t);
  const std::uint32_t two = 2;
  std::memcpy(bytes.data() + 8, &two, 4);
  EXPECT_NE(load_error(bytes).find("version 2 is for location tables"), std::string::npos)
      << load_error(bytes);
}

TEST(QTableField, TheFileSizeIsCheckedAgainstTheHeaderBeforeReading) {
  const testing::TestDir dir;
  std::string bytes = serialize_qtable(location_table());
  // The header claims 10^12 entries: refused from the first bytes, whatever follows.
  const std::uint64_t huge = 1000000000000ull;
  std::memcpy(bytes.data() + 36, &huge, 8);
  const std::string path = testing::spit(dir / "q.bin", bytes);
  try {
    load_qtable(path);
    FAIL() << "loaded";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("qtable.header.entries: expected a file of"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("got " + std::to_string(bytes.size()) + " bytes"),
              std::string::npos)
        << e.what();
  }
}

// --- save_qtable streams the file: serialize_qtable's bytes, no temporary left on failure ---

// A table of `states` entries of each key width and action count (keys valid for their design:
// small first words, the rest zero), the values distinct.
template <int W, int A>
AnyQTable filled(int delta, StateDesign design, std::uint64_t states) {
  QTable<W, A> t(delta, design);
  for (std::uint64_t i = 0; i < states; ++i) {
    typename QTable<W, A>::Key k{};
    k.w[0] = (i * 7919) % (states * 3 + 1);  // inserted out of order
    if (design == StateDesign::ObservationClaimed && W > 1) k.w[1] = i % kDirections;
    auto& row = *t.find_or_insert(k);
    for (int a = 0; a < A; ++a) row[a] = static_cast<double>(i) * 0.25 - a;
  }
  return t;
}

std::vector<std::pair<std::string, AnyQTable>> tables_of_every_width() {
  std::vector<std::pair<std::string, AnyQTable>> out;
  out.emplace_back("empty", make_qtable(2, 4));
  out.emplace_back("small", small_table());
  out.emplace_back("1x8", filled<1, 8>(2, StateDesign::Observation, 50));
  out.emplace_back("2x4 claimed", filled<2, 4>(2, StateDesign::ObservationClaimed, 60));
  out.emplace_back("2x8", filled<2, 8>(3, StateDesign::Observation, 30));
  out.emplace_back("4x4", filled<4, 4>(4, StateDesign::Observation, 20));
  out.emplace_back("8x8", filled<8, 8>(5, StateDesign::Observation, 20));
  AnyQTable located = location_table();
  record_field(located, two_cells(CellClass::Obstacle));
  out.emplace_back("location with field", std::move(located));
  // 40 bytes an entry: 1.5 MiB, more than the 1 MiB buffer holds.
  out.emplace_back("large", filled<1, 4>(2, StateDesign::Observation, 40000));
  return out;
}

TEST(QTableSave, TheStreamedFileIsSerializeQtablesBytesForEveryBuffer) {
  const testing::TestDir dir;
  for (const auto& [name, table] : tables_of_every_width()) {
    const std::string bytes = serialize_qtable(table);
    EXPECT_EQ(serialized_qtable_bytes(table), bytes.size()) << name;
    std::string streamed;  // stream_qtable's pieces (a checkpoint embeds the table so)
    stream_qtable(table, [&](const char* data, std::size_t n) { streamed.append(data, n); }, 1000);
    EXPECT_EQ(streamed, bytes) << name;
    std::string with_prefix = "prefix";
    append_qtable(table, with_prefix);
    EXPECT_EQ(with_prefix, "prefix" + bytes) << name;
    for (const std::size_t buffer :
         {std::size_t{1}, std::size_t{7}, std::size_t{100}, std::size_t{4096}, kSaveBufferBytes}) {
      const std::string path = (dir / "qtable.bin").string();
      save_qtable(table, path, buffer);
      EXPECT_EQ(testing::slurp(path), bytes) << name << ", buffer " << buffer;
    }
    const std::string path = (dir / "default" / "qtable.bin").string();
    save_qtable(table, path);
    ASSERT_EQ(testing::slurp(path), bytes) << name;
    EXPECT_EQ(serialize_qtable(load_qtable(path)), bytes) << name;
  }
  EXPECT_EQ(testing::files_of(dir).size(), 2u) << "no temporary file left";
}

TEST(QTableSave, AFolderThatIsAFileIsRefusedAndNothingIsWritten) {
  const testing::TestDir dir;
  testing::spit(dir / "run", "a file, not a folder");
  try {
    save_qtable(small_table(), (dir / "run" / "qtable.bin").string());
    FAIL() << "saved";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create folder"), std::string::npos) << e.what();
  }
  EXPECT_EQ(testing::files_of(dir).size(), 1u);
}

// A write refused halfway (past RLIMIT_FSIZE, SIGXFSZ ignored: write() fails with EFBIG) throws
// naming the temporary file, removes it and leaves the qtable.bin already there as it was.
TEST(QTableSave, AWriteRefusedHalfwayLeavesTheOldFileAndNoTemporary) {
  const testing::TestDir dir;
  const std::string path = (dir / "qtable.bin").string();
  save_qtable(small_table(), path);
  const std::string old_bytes = testing::slurp(path);
  const AnyQTable large = filled<1, 4>(2, StateDesign::Observation, 40000);
  std::string err;
  {
    const testing::FileSizeLimit limit(256 << 10);
    if (!limit.active()) GTEST_SKIP() << "file size limit already below 4 MiB";
    try {
      save_qtable(large, path, 64 << 10);
    } catch (const std::runtime_error& e) {
      err = e.what();
    }
  }
  EXPECT_NE(err.find("cannot write "), std::string::npos) << err;
  EXPECT_NE(err.find(".qtable.bin.fieldcov-"), std::string::npos) << err;
  const auto files = testing::files_of(dir);
  ASSERT_EQ(files.size(), 1u) << files.rbegin()->first;
  EXPECT_EQ(files.at("qtable.bin"), old_bytes);
}

}  // namespace
}  // namespace fieldcov::learner
