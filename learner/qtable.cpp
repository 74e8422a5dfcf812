#include "learner/qtable.h"

#include <bit>
#include <cmath>
#include <cstring>

#include <zlib.h>

#include "core/io.h"
#include "learner/designs.h"

namespace fieldcov::learner {

static_assert(std::endian::native == std::endian::little, "qtable.bin is written little-endian");

namespace {

constexpr char kMagic[8] = {'F', 'C', 'Q', 'T', 'A', 'B', 'L', 'E'};
constexpr std::uint32_t kFormatVersion = 1;
// magic, version, delta, window side, cell types, actions, key words, state design, entries
constexpr std::size_t kHeaderBytes = 8 + 7 * 4 + 8;
// Version 2 (location tables only): the header is followed by the field the table was trained
// on: columns, rows (u32 each) and the raster hash (u64) of FieldRaster.
constexpr std::uint32_t kFieldFormatVersion = 2;
constexpr std::size_t kFieldBytes = 4 + 4 + 8;
// The "state design" field (StateDesign); files of the paper's design (0) are unchanged.
constexpr std::uint32_t kStateLast = kStateDesigns - 1;

template <typename T>
T get(const std::string& in, std::size_t& at) {
  T v;
  std::memcpy(&v, in.data() + at, sizeof(T));
  at += sizeof(T);
  return v;
}

// The running CRC-32 `c` continued over `n` bytes (zlib takes uInt lengths: fed in chunks).
uLong crc_update(uLong c, const char* data, std::size_t n) {
  while (n > 0) {
    const uInt chunk = static_cast<uInt>(std::min<std::size_t>(n, 1u << 30));
    c = crc32(c, reinterpret_cast<const Bytef*>(data), chunk);
    data += chunk;
    n -= chunk;
  }
  return c;
}

std::uint32_t crc(const char* data, std::size_t n) {
  return static_cast<std::uint32_t>(crc_update(crc32(0L, Z_NULL, 0), data, n));
}

// Where write_table puts a table's bytes, and the CRC-32 of all it was given. StringOut appends
// them to a string (append_qtable; the CRC is taken over the string at the end); SinkOut sends
// them through a bounded buffer to a core::ByteSink (save_qtable; the CRC is updated each time
// the buffer is emptied). Both see the same calls, so both get the same bytes.
class StringOut {
 public:
  explicit StringOut(std::string& out) : m_out(out), m_start(out.size()) {}
  void reserve(std::size_t bytes) { m_out.reserve(m_start + bytes); }
  void write(const void* data, std::size_t n) { m_out.append(static_cast<const char*>(data), n); }
  std::uint32_t checksum() const { return crc(m_out.data() + m_start, m_out.size() - m_start); }

 private:
  std::string& m_out;
  std::size_t m_start;
};

class SinkOut {
 public:
  SinkOut(const core::ByteSink& sink, std::size_t buffer_bytes)
      : m_sink(sink), m_buffer(buffer_bytes), m_crc(crc32(0L, Z_NULL, 0)) {}
  void reserve(std::size_t) {}
  void write(const void* data, std::size_t n) {
    if (n > m_buffer.size() - m_used) drain();
    if (n > m_buffer.size()) {  // larger than the whole buffer: passed on as it is
      m_crc = crc_update(m_crc, static_cast<const char*>(data), n);
      m_sink(static_cast<const char*>(data), n);
      return;
    }
    std::memcpy(m_buffer.data() + m_used, data, n);
    m_used += n;
  }
  std::uint32_t checksum() {
    drain();
    return static_cast<std::uint32_t>(m_crc);
  }
  /// Sends what the buffer holds.
  void drain() {
    if (m_used == 0) return;
    m_crc = crc_update(m_crc, m_buffer.data(), m_used);
    m_sink(m_buffer.data(), m_used);
    m_used = 0;
  }

 private:
  const core::ByteSink& m_sink;
  std::vector<char> m_buffer;
  std::size_t m_used = 0;
  uLong m_crc;
};

template <typename T, class Out>
void put(Out& out, T v) {
  out.write(&v, sizeof(T));
}

// The bytes of qtable.bin (the one definition of its layout): header, entries sorted by key,
// CRC-32 of all before it.
template <int W, int A, class Out>
void write_table(const QTable<W, A>& q, Out& out) {
  const auto keys = q.sorted_keys();
  // (+ 16: room for a caller's trailer, such as a checkpoint's digest, without a copy)
  out.reserve(kHeaderBytes + kFieldBytes + keys.size() * (W * 8 + A * 8) + 4 + 16);
  out.write(kMagic, sizeof(kMagic));
  // Location tables that know their field are version 2 with the field after the header;
  // every other table is written as before (version 1).
  const bool with_field = q.design() == StateDesign::Location && q.field().has_value();
  put<std::uint32_t>(out, with_field ? kFieldFormatVersion : kFormatVersion);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(q.delta()));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(discretizer::window_side(q.delta())));
  put<std::uint32_t>(out, discretizer::kCellTypes);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(A));
  put<std::uint32_t>(out, W);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(q.design()));
  put<std::uint64_t>(out, keys.size());
  if (with_field) {
    put<std::uint32_t>(out, static_cast<std::uint32_t>(q.field()->cols));
    put<std::uint32_t>(out, static_cast<std::uint32_t>(q.field()->rows));
    put<std::uint64_t>(out, q.field()->hash);
  }
  // An entry: the key's words, then the row's values (both little-endian, as in memory).
  char entry[W * 8 + A * 8];
  for (const auto& k : keys) {
    static_assert(sizeof(k.w) == W * 8 && sizeof(typename QTable<W, A>::Row) == A * 8);
    std::memcpy(entry, k.w.data(), W * 8);
    std::memcpy(entry + W * 8, q.find(k)->data(), A * 8);
    out.write(entry, sizeof(entry));
  }
  put<std::uint32_t>(out, out.checksum());
}

core::InputError corrupt(const std::string& name, const std::string& key,
                         const std::string& expected, const std::string& found) {
  return core::InputError({name, 0, 0}, "qtable." + key, expected, found);
}

// 6^n, the exclusive upper limit of a key word holding n cells.
std::uint64_t word_limit(int n) {
  std::uint64_t v = 1;
  for (int i = 0; i < n; ++i) v *= discretizer::kCellTypes;
  return v;
}

// Exclusive upper limit of key word j of a table of `info`.
std::uint64_t key_word_limit(const QTableInfo& info, int j) {
  const int cells = discretizer::key_cells(info.delta);
  const KeyLayout layout = key_layout(info.design);
  if (layout == KeyLayout::Cell) return j == 0 ? (std::uint64_t{1} << 32) : 1;
  if (layout == KeyLayout::WindowDigit && j >= window_words(info.delta)) {
    return j == window_words(info.delta) ? kDirections : 1;
  }
  const int in_word =
      std::max(0, std::min(discretizer::kCellsPerWord, cells - j * discretizer::kCellsPerWord));
  return word_limit(in_word);
}

template <int W, int A>
AnyQTable read_entries(const std::string& bytes, std::size_t at, const QTableInfo& info,
                       const std::string& name) {
  QTable<W, A> table(info.delta, info.design);
  table.reserve(static_cast<std::size_t>(info.entries));
  const int cells = discretizer::key_cells(info.delta);
  typename QTable<W, A>::Key prev{};
  for (std::uint64_t e = 0; e < info.entries; ++e) {
    typename QTable<W, A>::Key key;
    for (int j = 0; j < W; ++j) {
      key.w[j] = get<std::uint64_t>(bytes, at);
      if (key.w[j] >= key_word_limit(info, j)) {
        throw corrupt(name, "entry[" + std::to_string(e) + "].key",
                      key_layout(info.design) == KeyLayout::Cell ? std::string("a cell index")
                      : j >= window_words(info.delta)
                          ? std::string("a direction digit 0..4, then zero words")
                          : "a packed window of " + std::to_string(cells) + " cells",
                      "an out-of-range key word");
      }
    }
    if (e > 0 && !(prev < key)) {
      throw corrupt(name, "entry[" + std::to_string(e) + "].key",
                    "keys in strictly increasing order", "a duplicate or unsorted key");
    }
    prev = key;
    auto& row = *table.find_or_insert(key);
    for (int a = 0; a < A; ++a) {
      row[a] = get<double>(bytes, at);
      if (!std::isfinite(row[a])) {
        throw corrupt(name, "entry[" + std::to_string(e) + "].value", "a finite number",
                      "NaN or infinity");
      }
    }
  }
  return table;
}

template <int A>
AnyQTable read_entries_words(const std::string& bytes, std::size_t at, const QTableInfo& info,
                             const std::string& name) {
  switch (info.key_words) {
    case 1:
      return read_entries<1, A>(bytes, at, info, name);
    case 2:
      return read_entries<2, A>(bytes, at, info, name);
    case 4:
      return read_entries<4, A>(bytes, at, info, name);
    default:
      return read_entries<8, A>(bytes, at, info, name);
  }
}

template <int A>
AnyQTable make_for_words(int delta, StateDesign design) {
  switch (state_key_words(delta, design)) {
    case 1:
      return QTable<1, A>(delta, design);
    case 2:
      return QTable<2, A>(delta, design);
    case 4:
      return QTable<4, A>(delta, design);
    default:
      return QTable<8, A>(delta, design);
  }
}

}  // namespace

AnyQTable make_qtable(int delta, int actions, StateDesign design) {
  FIELDCOV_ASSERT(actions == 4 || actions == 8);
  return actions == 4 ? make_for_words<4>(delta, design) : make_for_words<8>(delta, design);
}

int table_delta(const AnyQTable& t) {
  return std::visit([](const auto& q) { return q.delta(); }, t);
}
const char* state_design_name(StateDesign design) { return core::learner_state_name(design); }

StateDesign table_design(const AnyQTable& t) {
  return std::visit([](const auto& q) { return q.design(); }, t);
}
int table_actions(const AnyQTable& t) {
  return std::visit([](const auto& q) { return q.actions(); }, t);
}
std::size_t table_states(const AnyQTable& t) {
  return std::visit([](const auto& q) { return q.states(); }, t);
}
double table_bytes_per_state(const AnyQTable& t) {
  return std::visit([](const auto& q) { return q.bytes_per_state(); }, t);
}

void append_qtable(const AnyQTable& any, std::string& out) {
  std::visit(
      [&out](const auto& q) {
        StringOut to(out);
        write_table(q, to);
      },
      any);
}

std::string serialize_qtable(const AnyQTable& any) {
  std::string out;
  append_qtable(any, out);
  return out;
}

void stream_qtable(const AnyQTable& any, const core::ByteSink& sink, std::size_t buffer_bytes) {
  FIELDCOV_ASSERT(buffer_bytes > 0);
  std::visit(
      [&sink, buffer_bytes](const auto& q) {
        SinkOut to(sink, buffer_bytes);
        write_table(q, to);
        to.drain();
      },
      any);
}

std::uint64_t serialized_qtable_bytes(const AnyQTable& any) {
  return std::visit(
      [](const auto& q) -> std::uint64_t {
        constexpr int W = std::decay_t<decltype(q)>::kWords;
        const bool with_field = q.design() == StateDesign::Location && q.field().has_value();
        return kHeaderBytes + (with_field ? kFieldBytes : 0) +
               static_cast<std::uint64_t>(q.states()) *
                   static_cast<std::uint64_t>(W * 8 + q.actions() * 8) +
               4;
      },
      any);
}

void save_qtable(const AnyQTable& any, const std::string& path, std::size_t buffer_bytes) {
  core::write_file_atomic_stream(path, [&any, buffer_bytes](const core::ByteSink& sink) {
    stream_qtable(any, sink, buffer_bytes);
  });
}

namespace {

// The header, checked field by field (all but the entry count against the file size); `at` is
// left after it (and after the field section of a version-2 location table).
QTableInfo parse_header(const std::string& bytes, const std::string& name, std::size_t& at) {
  if (bytes.size() < kHeaderBytes + 4) {
    throw corrupt(name, "header", "at least " + std::to_string(kHeaderBytes + 4) + " bytes",
                  std::to_string(bytes.size()) + " bytes (truncated file?)");
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    throw corrupt(name, "header.magic", "a fieldcov qtable.bin (magic FCQTABLE)", "other bytes");
  }
  at = sizeof(kMagic);
  QTableInfo info;
  info.format_version = get<std::uint32_t>(bytes, at);
  if (info.format_version != kFormatVersion && info.format_version != kFieldFormatVersion) {
    throw corrupt(name, "header.version",
                  "format version " + std::to_string(kFormatVersion) + " (or " +
                      std::to_string(kFieldFormatVersion) + ": a location table with its field)",
                  std::to_string(info.format_version));
  }
  info.delta = static_cast<int>(get<std::uint32_t>(bytes, at));
  info.window_side = static_cast<int>(get<std::uint32_t>(bytes, at));
  info.cell_types = static_cast<int>(get<std::uint32_t>(bytes, at));
  info.actions = static_cast<int>(get<std::uint32_t>(bytes, at));
  info.key_words = static_cast<int>(get<std::uint32_t>(bytes, at));
  const std::uint32_t design = get<std::uint32_t>(bytes, at);
  info.entries = get<std::uint64_t>(bytes, at);
  if (info.delta < 1 || info.delta > discretizer::kMaxDelta) {
    throw corrupt(name, "header.delta", "1.." + std::to_string(discretizer::kMaxDelta),
                  std::to_string(info.delta));
  }
  if (info.window_side != discretizer::window_side(info.delta)) {
    throw corrupt(name, "header.window_side",
                  std::to_string(discretizer::window_side(info.delta)) + " (2 delta + 1 for delta " +
                      std::to_string(info.delta) + ")",
                  std::to_string(info.window_side));
  }
  if (info.cell_types != discretizer::kCellTypes) {
    throw corrupt(name, "header.cell_types",
                  std::to_string(discretizer::kCellTypes) + " (the cell classes of this fieldcov)",
                  std::to_string(info.cell_types));
  }
  if (info.actions != 4 && info.actions != 8) {
    throw corrupt(name, "header.actions", "4 or 8", std::to_string(info.actions));
  }
  if (design > kStateLast) {
    throw corrupt(name, "header.state",
                  "0 (observation), 1 (location), 2 (observation + direction) or 3 (observation + "
                  "claimed direction)",
                  std::to_string(design));
  }
  info.design = static_cast<StateDesign>(design);
  const int words = state_key_words(info.delta, info.design);
  if (info.key_words != words) {
    throw corrupt(name, "header.key_words",
                  std::to_string(words) + " (the key width of a " + state_design_name(info.design) +
                      " table of delta " + std::to_string(info.delta) + ")",
                  std::to_string(info.key_words));
  }
  if (info.format_version == kFieldFormatVersion) {
    if (info.design != StateDesign::Location) {
      throw corrupt(name, "header.version",
                    "format version " + std::to_string(kFormatVersion) + " for a " +
                        state_design_name(info.design) + " table (version " +
                        std::to_string(kFieldFormatVersion) + " is for location tables)",
                    std::to_string(info.format_version));
    }
    if (bytes.size() < kHeaderBytes + kFieldBytes + 4) {
      throw corrupt(name, "field", std::to_string(kFieldBytes) + " bytes of field after the header",
                    "a shorter file (truncated file?)");
    }
    FieldRaster f;
    f.cols = static_cast<int>(get<std::uint32_t>(bytes, at));
    f.rows = static_cast<int>(get<std::uint32_t>(bytes, at));
    f.hash = get<std::uint64_t>(bytes, at);
    info.field = f;
  }
  return info;
}

// The size a file with this header must have; throws when no file can.
std::uint64_t file_bytes(const QTableInfo& info, const std::string& name) {
  const std::uint64_t entry_bytes = 8ull * info.key_words + 8ull * info.actions;
  const std::uint64_t fixed = kHeaderBytes + (info.field ? kFieldBytes : 0) + 4;
  if (info.entries > (UINT64_MAX - fixed) / entry_bytes) {
    throw corrupt(name, "header.entries", "an entry count a file can hold",
                  std::to_string(info.entries));
  }
  return fixed + info.entries * entry_bytes;
}

void check_size(const QTableInfo& info, std::uint64_t size, const std::string& name) {
  const std::uint64_t want = file_bytes(info, name);
  if (size != want) {
    throw corrupt(name, "header.entries",
                  "a file of " + std::to_string(want) + " bytes for the header's " +
                      std::to_string(info.entries) + " entries",
                  std::to_string(size) + " bytes (truncated or padded file?)");
  }
}

}  // namespace

AnyQTable load_qtable_bytes(const std::string& bytes, const std::string& name,
                            QTableInfo* out_info) {
  std::size_t at = 0;
  const QTableInfo info = parse_header(bytes, name, at);
  check_size(info, bytes.size(), name);
  std::size_t crc_at = bytes.size() - 4;
  const std::uint32_t stored = get<std::uint32_t>(bytes, crc_at);
  const std::uint32_t actual = crc(bytes.data(), bytes.size() - 4);
  if (stored != actual) {
    throw corrupt(name, "checksum", "the CRC-32 of the file's bytes, " + std::to_string(actual),
                  std::to_string(stored) + " (corrupt file)");
  }
  if (out_info) *out_info = info;
  AnyQTable table = info.actions == 4 ? read_entries_words<4>(bytes, at, info, name)
                                      : read_entries_words<8>(bytes, at, info, name);
  if (info.field) set_table_field(table, *info.field);
  return table;
}

AnyQTable load_qtable(const std::string& path, QTableInfo* info) {
  // The header says how big the file must be: checked before the rest is read, so a wrong or
  // endless file (a device, a huge file) is refused after reading a few dozen bytes.
  const std::uint64_t size = core::input_file_size(path, "policy");
  const std::string head = core::read_file_head(path, kHeaderBytes + kFieldBytes + 4, "policy");
  std::size_t at = 0;
  if (head.size() < kHeaderBytes + 4) return load_qtable_bytes(head, path, info);  // too short
  check_size(parse_header(head, path, at), size, path);
  return load_qtable_bytes(core::read_file_bounded(path, size, "policy"), path, info);
}

FieldRaster field_raster(const discretizer::GridMap& map) {
  std::string bytes;
  bytes.reserve(map.cells.size());
  for (const discretizer::CellClass c : map.cells) {
    bytes.push_back(c == discretizer::CellClass::Free ? '.' : '#');
  }
  return FieldRaster{map.cols, map.rows,
                     core::digest64(std::to_string(map.cols) + "x" + std::to_string(map.rows) +
                                    "\n" + bytes)};
}

void record_field(AnyQTable& table, const discretizer::GridMap& map) {
  if (table_design(table) == StateDesign::Location) set_table_field(table, field_raster(map));
}

std::optional<FieldRaster> table_field(const AnyQTable& t) {
  return std::visit([](const auto& q) { return q.field(); }, t);
}

void set_table_field(AnyQTable& t, const FieldRaster& field) {
  std::visit([&](auto& q) { q.set_field(field); }, t);
}

}  // namespace fieldcov::learner
