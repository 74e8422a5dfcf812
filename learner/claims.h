#pragma once
// The balanced claims of the claimed-direction state (ClaimedDirectionKeys, learner/state_keys.h),
// computed on the world's padded grid without knowing the world.
//
// The split. Robot j claims target cell c when d_j(c) + w_j is least over the robots (d: moves
// over target cells, w: the robot's claim weight; ties to the lower index; a cell no robot
// reaches belongs to robot 0). That is an additively weighted Voronoi split, and it is computed
// as one multi-source search over the field, each robot starting at its weight: the robots'
// breadth-first fronts are advanced one level at a time, always the front with the least
// (w_j + level, j) first, and a cell belongs to the first front that reaches it. Every
// predecessor of c on a shortest path from j has the same least cost owner j (otherwise that
// owner would also win c), so a robot's region is the part of its own BFS tree it owns and the
// search gives exactly the least-cost owner, in O(F + N log N · levels) instead of the O(N · F)
// of one BFS per robot and an owner test over every robot per cell.
//
// The weights: kBalanceRounds rounds, from w = 0, of w_j += kBalanceRate (claimed_j − mean) /
// mean over the uncovered cells, one search per round, then one more search for the split the
// digits use.
//
// The digit of robot i: a BFS from its cell over target cells, stopped as soon as the level of
// its nearest claimed uncovered cells is done; among those the one with the fewest uncovered
// neighbours (first in BFS order at a tie; update()'s searches first prefer one the robot's last
// move heads into, see track_headings()), the digit 1 + the first move towards it. A robot that
// claims no uncovered cell points at the nearest uncovered one (its BFS stops there); 0: nothing
// uncovered is reachable. tests/learner/claims_test.cpp compares all of it, step by step, with
// the one-BFS-per-robot implementation this replaced.
//
// Exact keys (build()'s exact_keys: the incremental claims). The weights are integers in units
// of 2^-32 moves (kUnit per move; each balancing step rounded to the unit), so a cell's cost
// (level · kUnit + w_j, j) compares exactly, and the least-cost owner of a cell owns every cell of
// its shortest path there: the first front to reach a cell owns it, and no front passes through
// a cell it does not own. That lets a balancing round repair the split of the round before
// instead of searching the whole field again, for between two rounds only the weights change
// (the robots stand where they stood):
//   - every cell keeps its owner and level (its distance from the owner): a path of that owner,
//     so its cost under the new weights is at least its least cost;
//   - two neighbouring cells of one owner still agree (their levels are that owner's distances),
//     so only a border cell (a neighbour owned by another robot), a robot's own cell, or a cell a
//     front had not reached when the search stopped early can be offered a better cost;
//   - repair() makes those offers and runs the multi-source search from them in (cost, owner)
//     order, each cell taking the first offer better than what it holds and offering itself to
//     its neighbours; once no offer left can win an uncovered cell (its cost above every
//     uncovered cell's) it stops and keeps the offers left for the next round.
// The result is the split a whole search gives (tests/learner/exact_claims_test.cpp compares the
// two at every joint step of whole episodes, and the split with one BFS per robot), at the cost
// of the border cells and the cells that change owner (measured on 64 x 64 with 16 robots: a
// border of a fifth of the field, 5 % of it changing owner per round).
// Against the exact design's floating-point weights, the rounding moves an owner only where two
// robots' costs tie to within the rounding (at most 2^-33 per round). And since every training
// episode starts from the same cells, update()'s first split of an episode that starts where the
// last one did takes the weights that one's rounds found and searches once.
//
// Failures ([failures], env/realism.h): set_failed() takes robots out of the split. A failed
// robot's cell stops being a target cell, its front is never started (it claims nothing, its
// digit is 0), the balancing mean is over the survivors, the cells no survivor reaches count for
// the first survivor, and the incremental claims split again at once: the failed robot's share
// goes to the others.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <span>
#include <utility>
#include <vector>

#include "core/error.h"
#include "env/actions.h"

namespace fieldcov::learner {

/// The claims and direction digits of a team on one padded grid (see the top of this file).
class ClaimSplit {
 public:
  static constexpr int kBalanceRounds = 10;
  static constexpr double kBalanceRate = 0.5;
  /// Balancing rounds of each split of update(), from the weights of the last one
  /// (docs/tuned-learner.md: 1, 3, 5 and 10 were measured; 5 is as good as 10 on generated fields
  /// at 1.5 times the speed).
  static constexpr int kIncrementalRounds = 5;
  /// Keys this close to a cell's owner's count as tied (see split()).
  static constexpr double kTie = 1e-9;

  /// The grid: per padded cell whether it is a target cell, the target cells' padded indices,
  /// the row stride of the padded grid, and the team size.
  /// With `exact_keys` (the incremental claims) the weights are integers in units of 2^-32 moves,
  /// so that costs compare exactly, and a balancing round after the first repairs the split of the
  /// round before instead of searching the whole field (see "Exact keys" at the top of this file).
  void build(std::vector<std::uint8_t> target, std::vector<std::int32_t> cells, std::int32_t stride,
             int robots, bool exact_keys = false) {
    m_exact = exact_keys;
    m_repairs = 0;
    m_target = std::move(target);
    m_cells = std::move(cells);
    m_stride = stride;
    m_robots = robots;
    const std::size_t padded = m_target.size();
    m_cell.assign(padded, SplitCell{});
    m_open.assign(padded, 0);
    m_split_step = -1;
    m_period = std::max(
        1, static_cast<int>(std::lround(
               2.0 * std::sqrt(static_cast<double>(m_cells.size()) / std::max(1, robots)))));
    m_advance = 0;
    m_seen.assign(padded, 0);
    m_tree.assign(padded + 1, TreeCell{});  // every target cell, and the slot after the last
    m_generation = 0;
    m_seen_generation = 0;
    const auto n = static_cast<std::size_t>(robots);
    m_weight.assign(n, 0.0);
    m_units.assign(n, 0);
    m_max_level.assign(n, -1);
    m_mark.assign(padded, 0);
    m_marked.clear();
    m_pending.clear();
    m_start_robots.clear();
    m_batch.assign(n, {});
    m_at.assign(n, 0);
    m_claimed.assign(n, 0);
    m_reached.assign(n, 0);
    m_digit.assign(n, 0);
    m_front.assign(n, {});
    m_front_size.assign(n, 0);
    m_level.assign(n, 0);
    m_path.assign(n, {});
    m_path_pos.assign(n, 0);
    m_detours.assign(n, 0);
    m_path_generation.assign(n, 0);
    m_prev_cell.clear();
    m_heading.assign(n, 0);
    m_failed.clear();
    m_alive = robots;
  }

  /// Robots marked failed since build().
  int failed_count() const { return m_robots - m_alive; }
  /// Marks the robots of `failed` (per robot, 1: failed; empty: none) failed, standing on padded
  /// cells `robots`; a change forces the next update() to split again.
  void set_failed(std::span<const std::uint8_t> failed, std::span<const std::int32_t> robots) {
    if (failed.empty()) return;
    if (m_failed.empty()) m_failed.assign(static_cast<std::size_t>(m_robots), 0);
    for (int j = 0; j < m_robots; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      if (!failed[ju] || m_failed[ju]) continue;
      m_failed[ju] = 1;
      --m_alive;
      m_target[static_cast<std::size_t>(robots[ju])] = 0;
      m_split_step = -1;
      m_start_robots.clear();
    }
  }

  /// Claims and digits for robots standing on padded cells `robots`, with per padded cell visit
  /// counts `visits` (0: uncovered).
  /// With `keep_paths`, each robot's path to the cell its digit points at is kept for update().
  template <class Visits>
  void compute(std::span<const std::int32_t> robots, const Visits& visits,
               bool keep_paths = false) {
    const int n = m_robots;
    std::fill(m_weight.begin(), m_weight.end(), 0.0);
    std::fill(m_units.begin(), m_units.end(), 0);
    std::int64_t uncovered = 0;
    for (const std::int32_t p : m_cells) uncovered += visits[static_cast<std::size_t>(p)] == 0;
    int round = 0;
    if (m_alive >= 2 && uncovered > 0) {
      const double mean = static_cast<double>(uncovered) / m_alive;
      for (; round < kBalanceRounds; ++round) {
        split_round(robots, visits, uncovered, round == 0);
        move_weights(mean);
      }
    }
    split_round(robots, visits, uncovered, round == 0);
    for (int i = 0; i < n; ++i) {
      m_digit[static_cast<std::size_t>(i)] = failed(i)    ? 0
                                             : keep_paths ? search_path(robots, visits, i)
                                                          : digit(robots, visits, i);
    }
  }

  /// The incremental claims (StateDesign::ObservationClaimedIncremental): at joint step 0 the
  /// claims and weights of compute(); after that the weights are carried from split to split and
  /// a split is redone, with kIncrementalRounds balancing rounds, only every period() joint steps
  /// (the robots' claims are kept in between, and each robot's claimed uncovered cells counted down
  /// as they are covered); each robot's digit is searched as in compute() and the path of the
  /// search kept: while the robot moves along it (or rejoins it after a step off it, follow()), its
  /// end is uncovered and no split has happened, the digit is the next move on it (between splits
  /// the end stays one of the robot's nearest claimed uncovered cells, so on the path the digit is
  /// a searched one up to ties, and after k rejoins it points along a way at most 2k moves longer
  /// than a shortest one). `step` is the state's joint step count.
  template <class Visits>
  void update(std::span<const std::int32_t> robots, const Visits& visits, std::int64_t step) {
    const int n = m_robots;
    track_headings(robots, step);
    if (step == 0 || m_split_step < 0 || step < m_split_step) {
      if (m_exact && same_start(robots, visits)) {
        // The start of the last first split again (every episode of a training run starts so):
        // its balanced weights, and one search with them.
        m_units = m_start_units;
        for (std::size_t j = 0; j < m_units.size(); ++j) {
          m_weight[j] = static_cast<double>(m_units[j]) / static_cast<double>(kUnit);
        }
        std::int64_t uncovered = 0;
        for (const std::int32_t p : m_cells) uncovered += visits[static_cast<std::size_t>(p)] == 0;
        split_exact(robots, visits, uncovered);
        for (int i = 0; i < n; ++i) {
          m_digit[static_cast<std::size_t>(i)] = failed(i) ? 0 : search_path(robots, visits, i);
        }
      } else {
        compute(robots, visits, true);
        if (m_exact) remember_start(robots, visits);
      }
      m_split_step = step;
      return;
    }
    if (step - m_split_step >= m_period) {
      std::int64_t uncovered = 0;
      for (const std::int32_t p : m_cells) uncovered += visits[static_cast<std::size_t>(p)] == 0;
      for (int round = 0; round < kIncrementalRounds; ++round) {
        split_round(robots, visits, uncovered, round == 0);
        if (m_alive < 2 || uncovered == 0) break;
        move_weights(static_cast<double>(uncovered) / m_alive);
      }
      m_split_step = step;
    } else {
      // Coverage changes where robots stand (in the physics world also along their way, where
      // a count that is too high costs a longer digit search, never a different digit).
      for (int i = 0; i < n; ++i) {
        const auto pi = static_cast<std::size_t>(robots[static_cast<std::size_t>(i)]);
        if (m_open[pi] == m_generation && visits[pi] != 0) {
          m_open[pi] = 0;
          --m_reached[static_cast<std::size_t>(m_cell[pi].owner)];
        }
      }
    }
    for (int i = 0; i < n; ++i) {
      m_digit[static_cast<std::size_t>(i)] = failed(i) ? 0 : follow(robots, visits, i);
    }
  }

  /// Joint steps between the incremental splits: about twice the width of a robot's share of the
  /// field, 2 sqrt(target cells / robots) (docs/tuned-learner.md: a quarter of that covered the
  /// generated fields no better, at a third of the speed).
  int period() const { return m_period; }

  /// The robot that claims padded cell `c` in the last split, for an uncovered cell (a split
  /// stops once every uncovered cell has its owner: a covered cell's is that of a front that
  /// reached it, or 0).
  int owner(std::size_t c) const { return m_cell[c].settled == m_generation ? m_cell[c].owner : 0; }
  /// Per robot: the digit after the last compute().
  const std::vector<int>& digits() const { return m_digit; }
  /// Per robot: the claim weight w_j after the last compute() (with exact keys: the integer
  /// weight times 2^-32, which a double holds exactly).
  const std::vector<double>& weights() const { return m_weight; }
  /// With exact keys, whether the rounds after the first of a split repair the round before
  /// (the default) or search the whole field again: the same split either way, for tests.
  void set_repair(bool repair) { m_repair = repair; }
  /// With exact keys: the rounds repaired since build().
  std::int64_t repairs() const { return m_repairs; }
  /// Exact keys: one move in weight units.
  static constexpr std::int64_t kUnit = std::int64_t{1} << 32;

 private:
  bool failed(int j) const { return !m_failed.empty() && m_failed[static_cast<std::size_t>(j)]; }

  using Front = std::pair<double, int>;  // (w_j + level, j): the order fronts advance in

  // A round's split: a search of the whole field, or with exact keys after the first round of a
  // split, a repair of the round before.
  template <class Visits>
  void split_round(std::span<const std::int32_t> robots, const Visits& visits,
                   std::int64_t uncovered, bool first) {
    if (!m_exact) {
      split(robots, visits, uncovered);
    } else if (first || !m_repair) {
      split_exact(robots, visits, uncovered);
    } else {
      repair(robots, visits, uncovered);
      ++m_repairs;
    }
  }

  // One balancing step: w_j += kBalanceRate (claimed_j − mean) / mean (with exact keys rounded
  // to the unit).
  void move_weights(double mean) {
    for (int j = 0; j < m_robots; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      if (failed(j)) continue;
      if (m_exact) {
        m_units[ju] += std::llround(kBalanceRate * (m_claimed[ju] - mean) / mean *
                                    static_cast<double>(kUnit));
        m_weight[ju] = static_cast<double>(m_units[ju]) / static_cast<double>(kUnit);
      } else {
        m_weight[ju] += kBalanceRate * (m_claimed[ju] - mean) / mean;
      }
    }
  }

  // With exact keys, the start of update()'s last first split (the robots' cells and which
  // target cells were uncovered) and the weights its balancing rounds found: a split from the
  // same start is the same, so its rounds need not run again (cleared by build() and failures).
  template <class Visits>
  bool same_start(std::span<const std::int32_t> robots, const Visits& visits) const {
    if (m_start_robots.empty() || !std::equal(robots.begin(), robots.end(),
                                              m_start_robots.begin(), m_start_robots.end())) {
      return false;
    }
    for (std::size_t k = 0; k < m_cells.size(); ++k) {
      if ((visits[static_cast<std::size_t>(m_cells[k])] == 0) != (m_start_open[k] != 0)) {
        return false;
      }
    }
    return true;
  }
  template <class Visits>
  void remember_start(std::span<const std::int32_t> robots, const Visits& visits) {
    m_start_robots.assign(robots.begin(), robots.end());
    m_start_open.resize(m_cells.size());
    for (std::size_t k = 0; k < m_cells.size(); ++k) {
      m_start_open[k] = visits[static_cast<std::size_t>(m_cells[k])] == 0;
    }
    m_start_units = m_units;
  }

  // A new split generation (the stamps cleared when they wrap).
  void next_generation() {
    if (++m_generation == 0) {
      for (SplitCell& c : m_cell) c.settled = 0;
      std::fill(m_open.begin(), m_open.end(), 0u);
      std::fill(m_mark.begin(), m_mark.end(), 0u);
      m_generation = 1;
    }
    if (m_generation == 1) std::fill(m_path_generation.begin(), m_path_generation.end(), 0u);
  }
  // A new stamp for SplitCell::queued.
  std::uint32_t next_advance() {
    if (++m_advance == 0) {
      for (SplitCell& c : m_cell) c.queued = 0;
      m_advance = 1;
    }
    return m_advance;
  }
  // Records target cell `c` as on a border between two robots' regions (once per split).
  void mark(std::int32_t c) {
    const auto ci = static_cast<std::size_t>(c);
    if (m_mark[ci] == m_generation) return;
    m_mark[ci] = m_generation;
    m_marked.push_back(c);
  }
  // The exact key of a settled cell: level · kUnit + its owner's weight.
  std::int64_t key_of(std::int32_t level, std::int32_t owner) const {
    return static_cast<std::int64_t>(level) * kUnit + m_units[static_cast<std::size_t>(owner)];
  }
  // After a split or a repair: the claims from the reached counts (the cells no robot reaches
  // count for the first survivor).
  void claims_from_reached(std::int64_t uncovered) {
    int first = 0;
    while (first + 1 < m_robots && failed(first)) ++first;
    std::int64_t reached = 0;
    for (int j = 0; j < m_robots; ++j) {
      m_claimed[static_cast<std::size_t>(j)] = m_reached[static_cast<std::size_t>(j)];
      reached += m_reached[static_cast<std::size_t>(j)];
    }
    m_claimed[static_cast<std::size_t>(first)] += static_cast<int>(uncovered - reached);
  }

  // The split with exact keys (see the top of this file): the fronts of split() on integer keys
  // (level · kUnit + w_j, j), where the first front to reach a cell owns it and no other front
  // passes through it. On the way it records, for repair(), the cells on a border between two
  // regions (m_marked) and the fronts left when it stops early (m_pending); in a cell,
  // SplitCell::last holds the owner's level (its distance from the owner).
  template <class Visits>
  void split_exact(std::span<const std::int32_t> robots, const Visits& visits,
                   std::int64_t uncovered) {
    const int n = m_robots;
    next_generation();
    m_marked.clear();
    m_pending.clear();
    using ExactFront = std::pair<std::int64_t, int>;
    std::priority_queue<ExactFront, std::vector<ExactFront>, std::greater<ExactFront>> fronts;
    for (int j = 0; j < n; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      m_level[ju] = 0;
      m_reached[ju] = 0;
      m_max_level[ju] = -1;
      if (failed(j)) {
        m_front_size[ju] = 0;
        continue;
      }
      if (m_front[ju].empty()) m_front[ju].resize(1);
      m_front[ju][0] = robots[ju];
      m_front_size[ju] = 1;
      fronts.emplace(m_units[ju], j);
    }
    std::int64_t reached = 0;
    SplitCell* const cell = m_cell.data();
    const std::uint8_t* const target = m_target.data();
    std::uint32_t* const open = m_open.data();
    const auto* const visit = std::data(visits);
    const std::uint32_t generation = m_generation;
    const std::array<std::int32_t, 4> offset = neighbour_offsets();
    while (!fronts.empty()) {
      const int j = fronts.top().second;
      fronts.pop();
      const auto ju = static_cast<std::size_t>(j);
      const std::int32_t level = m_level[ju];
      const std::uint32_t advance = next_advance();
      const std::size_t size = m_front_size[ju];
      if (m_next.size() < 4 * size) m_next.resize(4 * size);
      const std::int32_t* const front = m_front[ju].data();
      std::int32_t* const next = m_next.data();
      std::size_t queued = 0;
      int claimed = 0;
      for (std::size_t f = 0; f < size; ++f) {
        const std::int32_t p = front[f];
        const auto pi = static_cast<std::size_t>(p);
        if (target[pi]) {
          SplitCell& c = cell[pi];
          if (c.settled == generation) continue;  // a front of a lower key owns it
          c.settled = generation;
          c.owner = j;
          c.last = level;
          if (visit[pi] == 0) {
            ++claimed;
            open[pi] = generation;
            m_max_level[ju] = level;
          }
        }
        for (const std::int32_t step : offset) {
          const std::int32_t q = p + step;
          const auto qi = static_cast<std::size_t>(q);
          if (!target[qi]) continue;
          SplitCell& d = cell[qi];
          if (d.settled == generation) {
            if (d.owner != j && target[pi]) {
              mark(p);
              mark(q);
            }
            continue;
          }
          // Whether another cell of this level queued it already is unpredictable: the slot
          // after the last is written either way, the count advances only for a new one.
          const bool enter = d.queued != advance;
          d.queued = advance;
          next[queued] = q;
          queued += enter;
        }
      }
      m_reached[ju] += claimed;
      reached += claimed;
      std::swap(m_front[ju], m_next);
      m_front_size[ju] = queued;
      if (queued > 0) ++m_level[ju];
      if (reached == uncovered) break;  // as in split()
      if (queued > 0) {
        fronts.emplace(static_cast<std::int64_t>(m_level[ju]) * kUnit + m_units[ju], j);
      }
    }
    // The fronts left: offers of their cells for the repairs.
    for (int j = 0; j < n; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      for (std::size_t f = 0; f < m_front_size[ju]; ++f) {
        m_pending.push_back({j, m_front[ju][f], m_level[ju]});
      }
      m_front_size[ju] = 0;
    }
    claims_from_reached(uncovered);
  }

  // The split of the current weights from the split of the weights before, robots where they
  // were (see the top of this file): a search from the cells whose offer to a neighbour may now
  // win there (the border cells, the robots' cells, the offers left from before), in the order
  // of (key, owner), each cell taking the first offer better than what it holds; it stops once
  // no offer left can win an uncovered cell (its key above every uncovered cell's) and keeps the
  // offers left for the next repair.
  template <class Visits>
  void repair(std::span<const std::int32_t> robots, const Visits& visits,
              std::int64_t uncovered) {
    const int n = m_robots;
    SplitCell* const cell = m_cell.data();
    const std::uint8_t* const target = m_target.data();
    std::uint32_t* const open = m_open.data();
    const auto* const visit = std::data(visits);
    const std::uint32_t generation = m_generation;
    const std::array<std::int32_t, 4> offset = neighbour_offsets();
    // Above every uncovered cell's key: no offer of a larger key can change a claim.
    bool any = false;
    std::int64_t limit = 0;
    for (int j = 0; j < n; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      if (failed(j) || m_max_level[ju] < 0) continue;
      const std::int64_t k = static_cast<std::int64_t>(m_max_level[ju]) * kUnit + m_units[ju];
      limit = any ? std::max(limit, k) : k;
      any = true;
    }
    if (!any) {
      claims_from_reached(uncovered);
      return;
    }
    // Whether robot j's offer of `level` beats what padded cell q holds (a cell no front
    // reached holds nothing).
    const auto wins = [&](int j, std::int32_t level, std::size_t q) {
      const SplitCell& d = cell[q];
      if (d.settled != generation) return true;
      if (d.owner == j) return level < d.last;  // one weight on both sides of the comparison
      const std::int64_t k = key_of(d.last, d.owner);
      const std::int64_t key = key_of(level, j);
      return key < k || (key == k && j < d.owner);
    };
    // The offers that can win now, per robot: those left for cells no front reached (an offer
    // left for a cell that a front reached since is made again by a border cell, or never wins:
    // its cell's owner is the offer's robot, at no larger level), the border cells' offers to
    // their neighbours, and the robots' offers of their own cells.
    for (int j = 0; j < n; ++j) m_batch[static_cast<std::size_t>(j)].clear();
    const auto offer = [&](int j, std::int32_t level, std::int32_t q) {
      m_batch[static_cast<std::size_t>(j)].push_back({level, q});
    };
    for (const Offer& o : m_pending) {
      if (cell[static_cast<std::size_t>(o.cell)].settled != generation) {
        offer(o.owner, o.level, o.cell);
      }
    }
    for (const std::int32_t c : m_marked) {
      const SplitCell& x = cell[static_cast<std::size_t>(c)];
      for (const std::int32_t step : offset) {
        const auto qi = static_cast<std::size_t>(c + step);
        if (target[qi] && wins(x.owner, x.last + 1, qi)) offer(x.owner, x.last + 1, c + step);
      }
    }
    for (int j = 0; j < n; ++j) {
      if (failed(j)) continue;
      const std::int32_t p = robots[static_cast<std::size_t>(j)];
      if (target[static_cast<std::size_t>(p)]) {
        if (wins(j, 0, static_cast<std::size_t>(p))) offer(j, 0, p);
      } else {
        for (const std::int32_t step : offset) {
          const auto qi = static_cast<std::size_t>(p + step);
          if (target[qi] && wins(j, 1, qi)) offer(j, 1, p + step);
        }
      }
    }
    // The search: per robot its offers by level (m_batch sorted, m_at the next one), the robots
    // in the order of (key of their next level, index); a robot's level is taken as one batch
    // (its offers have one key), and what it offers on goes to its next level.
    using Next = std::pair<std::int64_t, int>;
    std::priority_queue<Next, std::vector<Next>, std::greater<Next>> robots_next;
    for (int j = 0; j < n; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      std::vector<LevelCell>& b = m_batch[ju];
      m_at[ju] = 0;
      if (b.empty()) continue;
      std::sort(b.begin(), b.end());
      robots_next.emplace(key_of(b[0].first, j), j);
    }
    const std::uint32_t done = next_advance();
    while (!robots_next.empty() && robots_next.top().first <= limit) {
      const int j = robots_next.top().second;
      robots_next.pop();
      const auto ju = static_cast<std::size_t>(j);
      std::vector<LevelCell>& b = m_batch[ju];
      const std::int32_t level = b[m_at[ju]].first;
      const std::int64_t key = key_of(level, j);
      const std::int64_t next_key = key + kUnit;
      // b grows at its end with the next level's offers, which sort after the rest of it
      // (levels above this one that were offered before the search are kept in order by a
      // merge below).
      const std::size_t end = b.size();
      std::size_t i = m_at[ju];
      for (; i < end && b[i].first == level; ++i) {
        const std::int32_t p = b[i].second;
        const auto ci = static_cast<std::size_t>(p);
        SplitCell& c = cell[ci];
        if (c.queued == done) continue;  // taken in this repair at a key at most this one
        if (c.settled == generation) {
          const std::int64_t k = key_of(c.last, c.owner);
          if (k < key || (k == key && c.owner <= j)) continue;  // holds a better one
          if (visit[ci] == 0) --m_reached[static_cast<std::size_t>(c.owner)];
        }
        c.settled = generation;
        c.owner = j;
        c.last = level;
        if (visit[ci] == 0) {
          ++m_reached[ju];
          open[ci] = generation;
          m_max_level[ju] = std::max(m_max_level[ju], level);
        }
        c.queued = done;
        for (const std::int32_t step : offset) {
          const std::int32_t q = p + step;
          const auto qi = static_cast<std::size_t>(q);
          if (!target[qi]) continue;
          const SplitCell& d = cell[qi];
          if (d.settled == generation) {
            const std::int64_t k = key_of(d.last, d.owner);
            if (k < next_key || (k == next_key && d.owner <= j)) {
              if (d.owner != j) {
                mark(p);
                mark(q);
              }
              continue;
            }
          }
          b.push_back({level + 1, q});
        }
      }
      m_at[ju] = i;
      if (b.size() > end && i < end && b[i].first <= level + 1) {
        // Offers of the next level made before the search, and ones beyond: keep b sorted.
        std::inplace_merge(b.begin() + static_cast<std::ptrdiff_t>(i),
                           b.begin() + static_cast<std::ptrdiff_t>(end), b.end());
      } else if (b.size() > end && i < end) {
        std::rotate(b.begin() + static_cast<std::ptrdiff_t>(i),
                    b.begin() + static_cast<std::ptrdiff_t>(end), b.end());
      }
      if (m_at[ju] < b.size()) robots_next.emplace(key_of(b[m_at[ju]].first, j), j);
    }
    // The offers left.
    m_pending.clear();
    for (int j = 0; j < n; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      const std::vector<LevelCell>& b = m_batch[ju];
      for (std::size_t i = m_at[ju]; i < b.size(); ++i) {
        m_pending.push_back({j, b[i].second, b[i].first});
      }
    }
    claims_from_reached(uncovered);
  }

  // One search: the owner of every target cell under m_weight; m_claimed gets each robot's
  // uncovered cells (those no robot reaches counted for robot 0), m_reached those it reaches.
  //
  // The fronts advance in the order of their keys fl(level + w_j), the same floating-point sums
  // the owner test compares, so the first front to enter a cell is its owner. Costs that tie in
  // exact arithmetic (w_j − w_k an integer: common, the weights are multiples of
  // kBalanceRate / mean) may round either way at different cells, so the owner of a cell need not
  // own its predecessors. A front therefore also passes through cells it reaches within kTie of
  // their owner's key, and a cell's owner is the first of the fronts that reach it: every robot
  // whose rounded cost can be least at a cell reaches it (its real cost there is within rounding
  // of the least, and so at every cell of its shortest path). Real differences between costs that
  // do not tie are at least 1 / (2 · uncovered cells), far above kTie.
  template <class Visits>
  void split(std::span<const std::int32_t> robots, const Visits& visits, std::int64_t uncovered) {
    const int n = m_robots;
    next_generation();
    std::priority_queue<Front, std::vector<Front>, std::greater<Front>> fronts;
    for (int j = 0; j < n; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      m_level[ju] = 0;
      m_claimed[ju] = 0;
      if (failed(j)) {
        m_front_size[ju] = 0;  // a failed robot claims nothing
        continue;
      }
      if (m_front[ju].empty()) m_front[ju].resize(1);
      m_front[ju][0] = robots[ju];
      m_front_size[ju] = 1;
      fronts.emplace(m_weight[ju], j);
    }
    std::int64_t reached = 0;
    // The loop reads the grid through locals: stores into the cells cannot then be taken to
    // change the members, which the compiler would otherwise reload after every store.
    SplitCell* const cell = m_cell.data();
    const std::uint8_t* const target = m_target.data();
    std::uint32_t* const open = m_open.data();
    const auto* const visit = std::data(visits);
    const std::uint32_t generation = m_generation;
    const std::array<std::int32_t, 4> offset = neighbour_offsets();
    while (!fronts.empty()) {
      const auto [key, j] = fronts.top();
      fronts.pop();
      const auto ju = static_cast<std::size_t>(j);
      const double next_key = static_cast<double>(m_level[ju] + 1) + m_weight[ju];
      // A cell goes into the next level once, however many of this level's cells reach it.
      const std::uint32_t advance = next_advance();
      const std::size_t size = m_front_size[ju];
      // Each cell queues at most its four neighbours. The buffers only grow, so that a level
      // costs no clearing of its buffer.
      if (m_next.size() < 4 * size) m_next.resize(4 * size);
      const std::int32_t* const front = m_front[ju].data();
      std::int32_t* const next = m_next.data();
      std::size_t queued = 0;
      int claimed = 0;
      for (std::size_t f = 0; f < size; ++f) {
        const std::int32_t p = front[f];
        const auto pi = static_cast<std::size_t>(p);
        SplitCell& c = cell[pi];
        if (target[pi]) {
          if (c.settled != generation) {
            c.settled = generation;
            c.owner = j;
            c.best = key;
            c.last = j;
            if (visit[pi] == 0) {
              ++claimed;
              open[pi] = generation;
            }
          } else if (c.last == j || key > c.best + kTie) {
            continue;  // entered already by this front, or owned at a lower cost
          } else {
            c.last = j;
          }
        }
        // A robot off the target cells (it only starts there) still searches from its cell.
        for (const std::int32_t step : offset) {
          const std::int32_t q = p + step;
          const auto qi = static_cast<std::size_t>(q);
          SplitCell& d = cell[qi];
          if (target[qi] && d.queued != advance &&
              (d.settled != generation || next_key <= d.best + kTie)) {
            d.queued = advance;
            next[queued++] = q;
          }
        }
      }
      m_claimed[ju] += claimed;
      reached += claimed;
      std::swap(m_front[ju], m_next);
      m_front_size[ju] = queued;
      // Every uncovered cell has its owner: what the fronts would enter from here on are covered
      // cells, whose owners nothing reads (claims, counts and digits are of uncovered cells).
      if (reached == uncovered) break;
      if (queued > 0) {
        ++m_level[ju];
        fronts.emplace(next_key, j);
      }
    }
    for (int j = 0; j < n; ++j) m_reached[static_cast<std::size_t>(j)] = m_claimed[j];
    int first = 0;  // the first survivor gets the cells no robot reaches
    while (first + 1 < n && failed(first)) ++first;
    m_claimed[static_cast<std::size_t>(first)] += static_cast<int>(uncovered - reached);
  }

  // The digit of robot i from a search (see the top of this file); `cell` (when not null) gets
  // the cell it points at, and m_tree_at where that cell is in m_tree, the search tree back to
  // the robot (-1: a neighbour of the robot).
  template <class Visits>
  int digit(std::span<const std::int32_t> robots, const Visits& visits, int i,
            std::int32_t* cell = nullptr) {
    const std::int32_t start = robots[static_cast<std::size_t>(i)];
    const bool claims = m_reached[static_cast<std::size_t>(i)] > 0;
    const int heading = m_heading[static_cast<std::size_t>(i)];  // 0 but in update()
    m_tree_at = -1;
    // Locals, as in split().
    const SplitCell* const split_cell = m_cell.data();
    const std::uint8_t* const target = m_target.data();
    const auto* const visit = std::data(visits);
    const std::uint32_t generation = m_generation;
    const std::array<std::int32_t, 4> offset = neighbour_offsets();
    if (visit[static_cast<std::size_t>(start)] != 0) {
      // The search's first level on its own: when a neighbour is uncovered and the robot's (or,
      // for a robot that claims nothing, uncovered at all), the search would end with that level
      // and point where this does (the robot has just covered the end of its way: most searches).
      int best = 0, best_open = 5;
      std::int32_t best_cell = -1;
      for (int a = 0; a < 4; ++a) {
        const std::int32_t q = start + offset[static_cast<std::size_t>(a)];
        const auto qi = static_cast<std::size_t>(q);
        if (!target[qi] || visit[qi] != 0) continue;
        if (!claims) {
          best = 1 + a;
          best_cell = q;
          break;
        }
        if ((split_cell[qi].settled == generation ? split_cell[qi].owner : 0) != i) continue;
        int open = 0;
        for (const std::int32_t step : offset) {
          const auto ri = static_cast<std::size_t>(q + step);
          open += target[ri] && visit[ri] == 0;
        }
        if (open < best_open || (open == best_open && 1 + a == heading && best != heading)) {
          best = 1 + a;
          best_cell = q;
          best_open = open;
        }
      }
      if (best != 0) {
        if (cell != nullptr) *cell = best_cell;
        return best;
      }
    }
    if (++m_seen_generation == 0) {  // the stamps wrapped: clear them
      std::fill(m_seen.begin(), m_seen.end(), 0);
      m_seen_generation = 1;
    }
    // The search tree in BFS order: a cell is entered once (its stamp set), and a neighbour is
    // written to the slot after the last entry whether it is entered or not (the stamp and the
    // slot are written either way, the count advances only when it is entered): no branch on
    // whether a neighbour is new, which is unpredictable.
    std::uint32_t* const stamp = m_seen.data();
    const std::uint32_t seen = m_seen_generation;
    TreeCell* const tree = m_tree.data();
    std::size_t tail = 0;
    tree[tail++] = {start, -1, 0, -1};
    stamp[static_cast<std::size_t>(start)] = seen;
    int digit = 0, nearest = 0;
    std::int32_t digit_at = -1, nearest_at = -1;
    std::int32_t digit_dist = std::numeric_limits<std::int32_t>::max();
    int digit_open = 5;
    for (std::size_t head = 0; head < tail; ++head) {
      const TreeCell at = tree[head];
      const auto pi = static_cast<std::size_t>(at.cell);
      if (at.dist > digit_dist) break;  // past the nearest claimed cells
      if (visit[pi] == 0) {
        const int move = 1 + at.first;
        if (nearest == 0) {
          nearest = move;
          nearest_at = static_cast<std::int32_t>(head);
          if (!claims && nearest != 0) break;  // claims nothing: the nearest is the answer
        }
        if ((split_cell[pi].settled == generation ? split_cell[pi].owner : 0) == i) {  // owner()
          int open = 0;
          for (const std::int32_t step : offset) {
            const auto qi = static_cast<std::size_t>(at.cell + step);
            open += target[qi] && visit[qi] == 0;
          }
          if (open < digit_open ||
              (open == digit_open && at.dist == digit_dist && move == heading && digit != heading)) {
            digit = move;
            digit_at = static_cast<std::int32_t>(head);
            digit_dist = at.dist;
            digit_open = open;
          }
        }
      }
      for (int a = 0; a < 4; ++a) {
        const std::int32_t q = at.cell + offset[static_cast<std::size_t>(a)];
        const auto qi = static_cast<std::size_t>(q);
        const bool enter = target[qi] != 0 && stamp[qi] != seen;
        stamp[qi] = seen;  // also harmless where not entered: a non-target cell or one seen
        tree[tail] = {q, static_cast<std::int32_t>(head), at.dist + 1, head == 0 ? a : at.first};
        tail += enter;
      }
    }
    m_tree_at = digit != 0 ? digit_at : nearest_at;
    if (cell != nullptr) *cell = m_tree_at < 0 ? -1 : tree[static_cast<std::size_t>(m_tree_at)].cell;
    return digit != 0 ? digit : nearest;
  }

  // The digit of robot i by a search, keeping the path from the robot to the cell it points at.
  template <class Visits>
  int search_path(std::span<const std::int32_t> robots, const Visits& visits, int i) {
    const auto iu = static_cast<std::size_t>(i);
    std::int32_t cell = -1;
    const int d = digit(robots, visits, i, &cell);
    std::vector<std::int32_t>& path = m_path[iu];
    path.clear();
    m_path_pos[iu] = 0;
    m_detours[iu] = 0;
    if (d == 0 || cell < 0) return d;
    if (m_tree_at < 0) {
      path.push_back(robots[iu]);  // a neighbour
      path.push_back(cell);
    } else {
      for (std::int32_t k = m_tree_at; k >= 0; k = m_tree[static_cast<std::size_t>(k)].parent) {
        path.push_back(m_tree[static_cast<std::size_t>(k)].cell);
      }
      std::reverse(path.begin(), path.end());
    }
    m_path_generation[iu] = m_generation;
    return d;
  }

  // update()'s digit of robot i: along the kept path while it is still good, else by a search.
  // A path is good while it was made since the last split, its end is uncovered, and the robot is
  // on it, one cell further along, or one cell off it: a robot that stepped off its path (an
  // exploration move, a move the table prefers) rejoins it, through the cell beside it when that
  // keeps the length (the robot is then on a shortest way again) or back onto the cell it left
  // (one move longer), at most kDetours times per search. A robot that claims nothing it reaches
  // heads for the nearest uncovered cell, which its owner covers soon: it keeps its way there
  // while more than kStaleReach moves of it are left (the uncovered cells it headed for are
  // beyond them) instead of searching again for the next nearest, far across the field, at every
  // step (measured: four fifths of the searched cells on 64 x 64 with 16 robots).
  static constexpr int kDetours = 2;
  static constexpr std::size_t kStaleReach = 4;
  template <class Visits>
  int follow(std::span<const std::int32_t> robots, const Visits& visits, int i) {
    const auto iu = static_cast<std::size_t>(i);
    std::vector<std::int32_t>& path = m_path[iu];
    if (path.size() < 2 || m_path_generation[iu] != m_generation) {
      return search_path(robots, visits, i);
    }
    if (visits[static_cast<std::size_t>(path.back())] != 0 &&
        (m_reached[iu] > 0 || path.size() <= m_path_pos[iu] + 1 + kStaleReach)) {
      return search_path(robots, visits, i);
    }
    std::size_t pos = m_path_pos[iu];
    const std::int32_t at = robots[iu];
    if (path[pos] != at) {
      if (pos + 2 < path.size() && path[pos + 1] == at) {
        ++pos;
      } else if (m_detours[iu] < kDetours && adjacent(path[pos], at)) {
        ++m_detours[iu];
        if (pos + 2 < path.size() && adjacent(at, path[pos + 2])) {
          path[++pos] = at;  // beside the path: on a way as short
        } else if (pos > 0) {
          path[--pos] = at;  // back onto the cell it left
        } else {
          path.insert(path.begin(), at);
        }
      } else {
        return search_path(robots, visits, i);
      }
    }
    m_path_pos[iu] = pos;
    return move_digit(path[pos + 1] - path[pos]);
  }

  // update()'s headings: per robot the digit of the last move it made (kept while it stands;
  // 0 at an episode's start and after a move that is not one of the four, as in the physics
  // world). A digit search prefers, among the nearest claimed cells with the fewest uncovered
  // neighbours, one the robot's heading leads towards (docs/tuned-learner.md: fewer revisits).
  void track_headings(std::span<const std::int32_t> robots, std::int64_t step) {
    if (step == 0 || m_prev_cell.size() != robots.size()) {
      m_prev_cell.assign(robots.begin(), robots.end());
      std::fill(m_heading.begin(), m_heading.end(), 0);
      return;
    }
    const std::array<std::int32_t, 4> offset = neighbour_offsets();
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const std::int32_t moved = robots[i] - m_prev_cell[i];
      if (moved == 0) continue;
      m_heading[i] = 0;
      for (int a = 0; a < 4; ++a) {
        if (offset[static_cast<std::size_t>(a)] == moved) m_heading[i] = 1 + a;
      }
      m_prev_cell[i] = robots[i];
    }
  }

  // Padded-index steps of the four moves, in action order.
  std::array<std::int32_t, 4> neighbour_offsets() const {
    std::array<std::int32_t, 4> offset{};
    for (int a = 0; a < 4; ++a) {
      offset[static_cast<std::size_t>(a)] = env::kActionDRow[a] * m_stride + env::kActionDCol[a];
    }
    return offset;
  }
  bool adjacent(std::int32_t a, std::int32_t b) const {
    const std::int32_t d = a > b ? a - b : b - a;
    return d == 1 || d == m_stride;
  }
  int move_digit(std::int32_t step) const {
    for (int a = 0; a < 4; ++a) {
      if (env::kActionDRow[a] * m_stride + env::kActionDCol[a] == step) return 1 + a;
    }
    FIELDCOV_ASSERT(false);  // a path moves one cell at a time
    return 0;
  }

  std::vector<std::uint8_t> m_target;  ///< per padded cell: a target cell
  std::vector<std::int32_t> m_cells;   ///< padded indices of the target cells
  std::int32_t m_stride = 0;
  int m_robots = 0;
  // The split, per padded cell: its owner and its owner's key, valid where settled ==
  // m_generation; the last front that entered it; the front advance (m_advance) that last put it
  // into a front's next level. One record per cell, so that a cell's test reads one cache line.
  struct SplitCell {
    double best = 0.0;
    std::uint32_t settled = 0;
    std::int32_t owner = 0;
    std::int32_t last = -1;
    std::uint32_t queued = 0;
  };
  std::vector<SplitCell> m_cell;
  std::uint32_t m_advance = 0;
  std::vector<std::uint32_t> m_open;  ///< == m_generation: uncovered when split, not covered since
  std::int64_t m_split_step = -1;     ///< joint step of the last split (update())
  int m_period = 1;                   ///< joint steps between update()'s splits
  std::uint32_t m_generation = 0;
  std::vector<std::vector<std::int32_t>> m_front;  ///< per robot: its search's current level
  std::vector<std::size_t> m_front_size;           ///< per robot: that level's cells in m_front
  std::vector<int> m_level;                        ///< per robot: that level's distance
  std::vector<std::int32_t> m_next;
  std::vector<double> m_weight;  ///< per robot: claim weight w_j
  // Exact keys (build()'s exact_keys): the weights in units of kUnit, per robot the level of its
  // farthest uncovered cell (-1: none; an upper bound after repairs), the border cells of the
  // split (m_marked, stamped in m_mark) and the offers a split or repair left for the next one.
  struct Offer {  ///< robot `owner` at `level` moves from it offers itself to `cell`
    std::int32_t owner;
    std::int32_t cell;
    std::int32_t level;
  };
  bool m_exact = false;
  bool m_repair = true;
  std::int64_t m_repairs = 0;
  std::vector<std::int64_t> m_units;
  std::vector<std::int32_t> m_max_level;
  std::vector<std::uint32_t> m_mark;
  std::vector<std::int32_t> m_marked;
  std::vector<Offer> m_pending;
  using LevelCell = std::pair<std::int32_t, std::int32_t>;  // (level, padded cell): an offer
  std::vector<std::vector<LevelCell>> m_batch;  ///< per robot: repair()'s offers, by level
  std::vector<std::size_t> m_at;                ///< per robot: its next offer in m_batch
  std::vector<std::int32_t> m_start_robots;     ///< update()'s last first split: robots' cells
  std::vector<std::uint8_t> m_start_open;       ///< per target cell: uncovered there
  std::vector<std::int64_t> m_start_units;      ///< the weights its rounds found
  std::vector<int> m_claimed;    ///< per robot: uncovered cells claimed in the last split
  std::vector<int> m_reached;    ///< per robot: of those, the ones it reaches
  std::vector<int> m_digit;      ///< per robot: the claimed direction digit
  // The digit search: per padded cell the stamp of the last search that entered it; the search
  // tree in BFS order (a cell, the entry it was entered from, its distance, the first move
  // towards it); where the cell the last search points at is in it (-1: a neighbour).
  struct TreeCell {
    std::int32_t cell;
    std::int32_t parent;
    std::int32_t dist;
    std::int32_t first;
  };
  std::vector<std::uint32_t> m_seen;
  std::uint32_t m_seen_generation = 0;
  std::vector<TreeCell> m_tree;
  std::int32_t m_tree_at = -1;
  // update()'s kept paths, per robot: the cells from where it was when its digit was searched to
  // the cell the digit points at, its position on it, and the split it was made in.
  std::vector<std::vector<std::int32_t>> m_path;
  std::vector<std::size_t> m_path_pos;
  std::vector<int> m_detours;  ///< per robot: detours rejoined since its path was searched
  std::vector<std::uint32_t> m_path_generation;
  std::vector<std::int32_t> m_prev_cell;  ///< per robot: its cell at the last update()
  std::vector<int> m_heading;             ///< per robot: the digit of its last move (0: none)
  std::vector<std::uint8_t> m_failed;     ///< per robot: failed (empty: none)
  int m_alive = 0;                     ///< robots not failed
};

}  // namespace fieldcov::learner
