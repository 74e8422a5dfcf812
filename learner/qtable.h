#pragma once
// One Q-table shared by all robots, keyed by the packed observation: an Abseil flat hash map
// from key to the row of action values, stored inline in the slot, so a lookup touches one
// slot instead of a slot and a separate row. Rows move only when the table grows (rehash);
// the learning loop re-finds its rows then (see capacity()).
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <absl/container/flat_hash_map.h>

#include "core/error.h"
#include "core/io.h"
#include "core/scenario.h"
#include "discretizer/grid_map.h"
#include "discretizer/observation.h"
#include "learner/huge_pages.h"

namespace fieldcov::learner {

/// What a table's keys are (stored in qtable.bin's header field "state design"): the scenario's
/// `learner.state` (core/scenario.h). The key maker of each is in learner/designs.h.
using StateDesign = core::LearnerState;

/// The scenario's `learner.state` text of a design ("observation", "location",
/// "observation+direction", "observation+claimed").
const char* state_design_name(StateDesign design);

/// Values of the direction word of StateDesign::ObservationDirection and ObservationClaimed:
/// 0 none, 1 + action.
inline constexpr int kDirections = 5;

/// Key words the window of radius delta fills (before rounding to a supported width).
constexpr int window_words(int delta) {
  return (discretizer::key_cells(delta) + discretizer::kCellsPerWord - 1) /
         discretizer::kCellsPerWord;
}

/// The field a location-state table was trained on: its raster's size and a hash of which
/// cells are free (field_raster). A location key is a cell index, meaningless on another raster,
/// so such a table is refused on a field whose FieldRaster differs; observation keys are local
/// and their tables carry none.
struct FieldRaster {
  int cols = 0;
  int rows = 0;
  std::uint64_t hash = 0;  ///< core::digest64 of "<cols>x<rows>\n" and a '.' or '#' per cell
  bool operator==(const FieldRaster&) const = default;
};

/// The FieldRaster of a grid map (free cells '.', every other class '#').
FieldRaster field_raster(const discretizer::GridMap& map);

/// A Q-table for keys of W 64-bit words and A actions (4 or 8).
template <int W, int A>
class QTable {
 public:
  using Key = discretizer::ObsKey<W>;
  /// The action values of one state, in action order.
  using Row = std::array<double, A>;
  /// Key width in 64-bit words.
  static constexpr int kWords = W;
  /// Number of actions.
  static constexpr int kActions = A;

  /// An empty table for observation radius `delta` (cells) whose keys are of `design`.
  explicit QTable(int delta, StateDesign design = StateDesign::Observation)
      : m_delta(delta), m_design(design) {}

  int delta() const { return m_delta; }
  /// What the keys are.
  StateDesign design() const { return m_design; }
  static constexpr int actions() { return A; }
  /// The field a location table was trained on (nullopt: not recorded, or another design).
  const std::optional<FieldRaster>& field() const { return m_field; }
  void set_field(const FieldRaster& field) { m_field = field; }
  /// Number of states (rows).
  std::size_t states() const { return m_index.size(); }
  /// Slots allocated; it changes exactly when a growth moved the rows.
  std::size_t capacity() const { return m_index.capacity(); }

  /// Row of `key`, inserted with zeros when unseen (the paper's defaultdict). The pointer stays
  /// valid until an insertion changes capacity().
  [[gnu::always_inline]] Row* find_or_insert(const Key& key) {
    return &m_index.try_emplace(key).first->second;
  }
  /// Row of `key`, inserted as a copy of `init` when unseen (optimistic initial values, the
  /// claimed design's prior).
  Row* find_or_insert(const Key& key, const Row& init) {
    const auto [it, inserted] = m_index.try_emplace(key);
    if (inserted) it->second = init;
    return &it->second;
  }
  /// Row of `key`, or null when unseen (never inserts).
  Row* find_existing(const Key& key) {
    const auto it = m_index.find(key);
    return it == m_index.end() ? nullptr : &it->second;
  }
  /// Row of `key`, or `fallback` when unseen.
  const Row* find_or(const Key& key, const Row* fallback) const {
    const auto it = m_index.find(key);
    return it == m_index.end() ? fallback : &it->second;
  }
  /// Row of `key`, or the shared all-zero row when unseen.
  const Row* find(const Key& key) const {
    const auto it = m_index.find(key);
    return it == m_index.end() ? &kZero : &it->second;
  }
  /// True when `key` has a row.
  bool contains(const Key& key) const { return m_index.contains(key); }
  /// Starts loading the memory a lookup of `key` will touch (overlaps the robots' misses).
  void prefetch(const Key& key) const { m_index.prefetch(key); }
  /// Makes room for `states` keys without growing.
  void reserve(std::size_t states) { m_index.reserve(states); }

  /// All keys, sorted (for saving and anything whose result must not depend on hash order).
  std::vector<Key> sorted_keys() const {
    std::vector<Key> keys;
    keys.reserve(m_index.size());
    for (const auto& kv : m_index) keys.push_back(kv.first);
    std::sort(keys.begin(), keys.end());
    return keys;
  }

  /// Bytes held per state: slots (key, row, control byte) at the current load factor.
  double bytes_per_state() const {
    if (m_index.empty()) return 0.0;
    const double slot = sizeof(std::pair<const Key, Row>) + 1.0;
    return slot * static_cast<double>(m_index.capacity()) / static_cast<double>(m_index.size());
  }

 private:
  static constexpr Row kZero{};
  int m_delta;
  StateDesign m_design;
  std::optional<FieldRaster> m_field;
  absl::flat_hash_map<Key, Row, absl::Hash<Key>, std::equal_to<Key>,
                      HugePageAllocator<std::pair<const Key, Row>>>
      m_index;
};

/// A Q-table of whichever key width its radius needs and either action count.
using AnyQTable = std::variant<QTable<1, 4>, QTable<2, 4>, QTable<4, 4>, QTable<8, 4>, QTable<1, 8>,
                               QTable<2, 8>, QTable<4, 8>, QTable<8, 8>>;

/// An empty table of the right key width for `delta` (cells), `actions` (4 or 8) and `design`.
AnyQTable make_qtable(int delta, int actions, StateDesign design = StateDesign::Observation);

/// What a qtable.bin header says.
struct QTableInfo {
  std::uint32_t format_version = 0;
  int delta = 0;
  int window_side = 0;
  int cell_types = 0;
  int actions = 0;
  int key_words = 0;
  StateDesign design = StateDesign::Observation;
  std::uint64_t entries = 0;
  /// Format version 2 (location tables): the field the table was trained on.
  std::optional<FieldRaster> field;
};

/// The buffer save_qtable writes through by default.
inline constexpr std::size_t kSaveBufferBytes = std::size_t{1} << 20;

/// Writes the table to `path` atomically: header, entries sorted by key, CRC-32 trailer (a
/// location table with a field: format version 2, the field after the header; else version 1).
/// The bytes are serialize_qtable's, streamed through a buffer of `buffer_bytes` to the file
/// (core::write_file_atomic_stream) instead of built in memory: besides the table it holds a
/// sorted copy of the keys (8 bytes a key word, 16 a state at the claimed designs' 2 words) and
/// the buffer. Throws std::runtime_error when the file cannot be written (no temporary file and
/// no part of the new file is left; a file `path` already was stays as it was).
void save_qtable(const AnyQTable& table, const std::string& path,
                 std::size_t buffer_bytes = kSaveBufferBytes);
/// Reads a table; throws core::InputError naming the file and what is wrong with it. The
/// file's size is checked against its header before the rest is read; a folder, a FIFO or a
/// device is refused unread.
AnyQTable load_qtable(const std::string& path, QTableInfo* info = nullptr);
/// The same from bytes in memory (`name` is used in messages).
AnyQTable load_qtable_bytes(const std::string& bytes, const std::string& name,
                            QTableInfo* info = nullptr);
/// The bytes save_qtable writes.
std::string serialize_qtable(const AnyQTable& table);
/// The same bytes appended to `out`.
void append_qtable(const AnyQTable& table, std::string& out);
/// The same bytes given to `sink` through a buffer of `buffer_bytes` (save_qtable's stream; a
/// checkpoint file embeds the table so).
void stream_qtable(const AnyQTable& table, const core::ByteSink& sink,
                   std::size_t buffer_bytes = kSaveBufferBytes);
/// How many bytes serialize_qtable gives for `table`.
std::uint64_t serialized_qtable_bytes(const AnyQTable& table);

/// Radius, action count and state count of any table.
int table_delta(const AnyQTable& t);
StateDesign table_design(const AnyQTable& t);
int table_actions(const AnyQTable& t);
std::size_t table_states(const AnyQTable& t);
/// Bytes per state of any table.
double table_bytes_per_state(const AnyQTable& t);
/// The field of any table (FieldRaster), and setting it.
std::optional<FieldRaster> table_field(const AnyQTable& t);
void set_table_field(AnyQTable& t, const FieldRaster& field);
/// Records `map` as the field of a location-state table (other designs are left without one).
void record_field(AnyQTable& table, const discretizer::GridMap& map);

}  // namespace fieldcov::learner
