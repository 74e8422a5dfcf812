#pragma once
// One Q-table shared by all robots, keyed by the packed observation. Keys map to a dense row
// index in an Abseil flat hash map; the rows live in fixed-size blocks that never move, so row
// indices and pointers stay valid while the table grows and growth copies no values.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <absl/container/flat_hash_map.h>

#include "core/error.h"
#include "discretizer/observation.h"
#include "learner/huge_pages.h"

namespace fieldcov::learner {

/// A Q-table for keys of W 64-bit words.
template <int W>
class QTable {
 public:
  using Key = discretizer::ObsKey<W>;
  /// Key width in 64-bit words.
  static constexpr int kWords = W;
  /// Row index meaning "state never seen": its values read as zero.
  static constexpr std::uint32_t kNone = 0xffffffffu;

  /// An empty table for observation radius `delta` (cells) and `actions` moves.
  QTable(int delta, int actions) : m_delta(delta), m_actions(actions) {
    FIELDCOV_ASSERT(discretizer::key_words(delta) == W);
    m_zero.assign(static_cast<std::size_t>(actions), 0.0);
  }
  QTable(const QTable& o)
      : m_delta(o.m_delta), m_actions(o.m_actions), m_index(o.m_index), m_zero(o.m_zero) {
    for (const Block& b : o.m_blocks) {
      add_block();
      std::copy(b.get(), b.get() + block_values(), m_blocks.back().get());
    }
  }
  QTable(QTable&&) noexcept = default;
  QTable& operator=(QTable&&) noexcept = default;

  int delta() const { return m_delta; }
  int actions() const { return m_actions; }
  /// Number of states (rows).
  std::size_t states() const { return m_index.size(); }

  /// Row of `key`, inserted with zeros when unseen (the paper's defaultdict).
  std::uint32_t find_or_insert(const Key& key) {
    const auto [it, inserted] = m_index.try_emplace(key, static_cast<std::uint32_t>(m_index.size()));
    if (inserted && (it->second & (kBlockRows - 1)) == 0) add_block();
    return it->second;
  }
  /// Starts loading the memory a lookup of `key` will touch (overlaps the misses of the robots).
  void prefetch(const Key& key) const { m_index.prefetch(key); }
  /// Starts loading a row's values.
  void prefetch_row(std::uint32_t r) const {
    if (r != kNone) __builtin_prefetch(at(r));
  }
  /// Makes room for `states` keys without rehashing.
  void reserve(std::size_t states) { m_index.reserve(states); }

  /// Row of `key`, or kNone.
  std::uint32_t find(const Key& key) const {
    const auto it = m_index.find(key);
    return it == m_index.end() ? kNone : it->second;
  }
  /// The action values of a row (kNone gives zeros).
  const double* row(std::uint32_t r) const { return r == kNone ? m_zero.data() : at(r); }
  double* row(std::uint32_t r) {
    FIELDCOV_ASSERT(r != kNone);
    return at(r);
  }

  /// All keys, sorted (for saving and for anything whose result must not depend on hash order).
  std::vector<Key> sorted_keys() const {
    std::vector<Key> keys;
    keys.reserve(m_index.size());
    for (const auto& kv : m_index) keys.push_back(kv.first);
    std::sort(keys.begin(), keys.end());
    return keys;
  }

  /// Bytes held per state: hash slot (key, index, control byte) at the current load plus the row.
  double bytes_per_state() const {
    if (m_index.empty()) return 0.0;
    const double slot = sizeof(Key) + sizeof(std::uint32_t) + 1.0;
    const double rows = static_cast<double>(m_blocks.size() * kBlockRows);
    return (slot * static_cast<double>(m_index.capacity()) + rows * sizeof(double) * m_actions) /
           static_cast<double>(m_index.size());
  }

 private:
  static constexpr std::size_t kBlockRows = 32768;  ///< rows per block (a power of two)
  struct BlockFree {
    std::size_t bytes;
    void operator()(double* p) const { huge_free(p, bytes); }
  };
  using Block = std::unique_ptr<double[], BlockFree>;
  std::size_t block_values() const { return kBlockRows * static_cast<std::size_t>(m_actions); }
  void add_block() {
    const std::size_t bytes = block_values() * sizeof(double);
    auto* p = static_cast<double*>(huge_alloc(bytes));
    std::fill(p, p + block_values(), 0.0);  // unseen states read as zero
    m_blocks.emplace_back(p, BlockFree{bytes});
  }
  double* at(std::uint32_t r) const {
    return m_blocks[r / kBlockRows].get() + (r & (kBlockRows - 1)) * static_cast<std::size_t>(m_actions);
  }
  int m_delta;
  int m_actions;
  absl::flat_hash_map<Key, std::uint32_t, absl::Hash<Key>, std::equal_to<Key>,
                      HugePageAllocator<std::pair<const Key, std::uint32_t>>>
      m_index;
  std::vector<Block> m_blocks;
  std::vector<double> m_zero;
};

/// A Q-table of whichever key width its radius needs.
using AnyQTable = std::variant<QTable<1>, QTable<2>, QTable<4>, QTable<8>>;

/// An empty table of the right key width for `delta`.
AnyQTable make_qtable(int delta, int actions);

/// What a qtable.bin header says.
struct QTableInfo {
  std::uint32_t format_version = 0;
  int delta = 0;
  int window_side = 0;
  int cell_types = 0;
  int actions = 0;
  int key_words = 0;
  std::uint64_t entries = 0;
};

/// Writes the table to `path` atomically: header, entries sorted by key, CRC-32 trailer.
void save_qtable(const AnyQTable& table, const std::string& path);
/// Reads a table; throws core::InputError naming the file and what is wrong with it.
AnyQTable load_qtable(const std::string& path, QTableInfo* info = nullptr);
/// The same from bytes in memory (`name` is used in messages).
AnyQTable load_qtable_bytes(const std::string& bytes, const std::string& name,
                            QTableInfo* info = nullptr);
/// The bytes save_qtable writes.
std::string serialize_qtable(const AnyQTable& table);

/// Radius and action count of any table.
int table_delta(const AnyQTable& t);
int table_actions(const AnyQTable& t);
std::size_t table_states(const AnyQTable& t);

}  // namespace fieldcov::learner
