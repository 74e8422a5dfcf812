#pragma once
// The claimed-direction key maker as it was before the claims were computed by one multi-source
// search per round (learner/claims.h): one BFS per robot and an owner test over every robot per
// uncovered cell. Kept as the reference the fast version is compared with, step by step, in
// tests/learner/claims_test.cpp.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "learner/state_keys.h"

namespace fieldcov::learner::reference {

/// Observation window plus a *claimed* direction digit (StateDesign::ObservationClaimed). Where
/// DirectionKeys points every robot at the nearest uncovered cell, so robots near each other chase
/// the same cells, here each robot points at an uncovered cell it *claims*:
///   - the uncovered cells are split among the robots by a balanced Voronoi rule: robot i claims
///     cell c when d_i(c) + w_i is smallest (d: BFS distance over target cells; at equal cost the
///     lower index claims), with weights w_i found by kBalanceRounds rounds of
///     w_i += kBalanceRate * (claimed_i - mean) / mean from w = 0, so a robot with more uncovered
///     cells near it than the others gives its farthest ones to its neighbours (a DARP-like
///     split, recomputed every joint step from the current coverage and robot cells);
///   - among its nearest claimed uncovered cells (by d_i) it takes the one with the fewest
///     uncovered neighbours (Warnsdorff's rule: cover the cells that would otherwise be left
///     behind as holes first), ties to the first in BFS order;
///   - the digit is 1 + the first move of a shortest path to that cell (ties to the first action
///     in left, up, right, down order); a robot that claims no uncovered cell points at the
///     nearest uncovered cell, and 0 means no uncovered cell is reachable.
/// The digit is always given, also when the cell is in the window: the window does not show
/// what other robots claim. Computed each joint step from the shared coverage map and the
/// robots' cells (one BFS from every robot), in either world.
///
/// How run_episode_with uses the digit beyond the key:
///   - a state seen for the first time starts with kPrior on the move its digit points along, so
///     training starts from "follow the claim" and an unseen state in evaluation follows it
///     instead of tying to "left" (initial values are potential-based shaping in disguise,
///     Wiewiora 2003: the learned optimum is the same, only exploration changes);
///   - every greedy choice, in training and evaluation, is argmax_a Q(s, a) + kHeuristic [a is
///     the pointed move]: heuristically accelerated Q-learning (Bianchi, Ribeiro and Costa 2004).
///     The updates are the paper's (the bonus is not part of Q), so learned values override the
///     heuristic where they disagree by more than kHeuristic.
template <int Cells>
class ClaimedDirectionKeys {
 public:
  static constexpr StateDesign kDesign = StateDesign::ObservationClaimed;
  static constexpr KeyLayout kLayout = KeyLayout::WindowDigit;
  /// Initial value of the pointed-to move of a new state (docs/tuned-learner.md: 0, 0.5, 1, 2).
  static constexpr double kPrior = 1.0;
  /// Bonus of the pointed-to move in every greedy choice, trained or not (heuristically
  /// accelerated Q-learning; docs/tuned-learner.md: 0, 0.5, 1, 3, 10).
  static constexpr double kHeuristic = 1.0;
  /// Rounds and rate of the claim balancing (docs/tuned-learner.md: rounds 5..40, rates
  /// 0.1..1.2). The fixed-rate update can oscillate where whole groups of cells are at equal cost
  /// difference; the weights of the last round are kept.
  static constexpr int kBalanceRounds = 10;
  static constexpr double kBalanceRate = 0.5;

  template <class World>
  explicit ClaimedDirectionKeys(const World& world) : m_delta(world.delta()) {
    build(world);
  }

  /// The target cells and per-robot buffers of `world` (again when the layout changes).
  template <class World>
  void build(const World& world) {
    m_stride = world.stride();
    const std::size_t padded = mark_target_cells(world, m_delta, m_target, m_cells);
    const auto n = static_cast<std::size_t>(world.robots());
    m_dist.assign(n, std::vector<std::int32_t>(padded, kFar));
    m_first.assign(n, std::vector<std::int8_t>(padded, -1));
    m_order.assign(n, {});
    m_weight.assign(n, 0.0);
    m_claimed.assign(n, 0);
    m_digit.assign(n, 0);
  }

  template <class World>
  void prepare(const World& world, const typename World::State& state) {
    if constexpr (requires { world.layout_index(); }) {
      if (world.layout_index() != m_layout) {
        build(world);
        m_layout = world.layout_index();
      }
    }
    const int n = world.robots();
    for (int i = 0; i < n; ++i) bfs_from(i, world.to_padded(world.cell_of(state, i)));
    balance(state, n);
    for (int i = 0; i < n; ++i) m_digit[static_cast<std::size_t>(i)] = claimed_digit(state, i, n);
  }

  template <int W, class World>
  discretizer::ObsKey<W> key(const World& world, const typename World::State& state,
                             int robot) const {
    discretizer::ObsKey<W> k = world.template observe<W, Cells>(state, robot);
    k.w[window_words(m_delta)] =
        static_cast<std::uint64_t>(m_digit[static_cast<std::size_t>(robot)]);
    return k;
  }

  /// Each robot's digit after the last prepare().
  const std::vector<int>& digits() const { return m_digit; }
  /// Each robot's claim weight w_i after the last prepare().
  const std::vector<double>& weights() const { return m_weight; }
  /// The robot that claims padded cell `c` after the last prepare() (of `robots`).
  int claimant(std::int32_t c, int robots) const {
    return owner(static_cast<std::size_t>(c), robots);
  }

 private:
  // BFS over target cells from `start`: distance and first move of robot i to every cell.
  void bfs_from(int i, std::int32_t start) {
    auto& dist = m_dist[static_cast<std::size_t>(i)];
    auto& first = m_first[static_cast<std::size_t>(i)];
    auto& order = m_order[static_cast<std::size_t>(i)];
    for (const std::int32_t p : order) {
      dist[static_cast<std::size_t>(p)] = kFar;
      first[static_cast<std::size_t>(p)] = -1;
    }
    order.clear();
    dist[static_cast<std::size_t>(start)] = 0;
    order.push_back(start);
    for (std::size_t head = 0; head < order.size(); ++head) {
      const std::int32_t p = order[head];
      const auto pi = static_cast<std::size_t>(p);
      for (int a = 0; a < 4; ++a) {
        const std::int32_t q = p + env::kActionDRow[a] * m_stride + env::kActionDCol[a];
        const auto qi = static_cast<std::size_t>(q);
        if (m_target[qi] && dist[qi] == kFar) {
          dist[qi] = dist[pi] + 1;
          first[qi] = p == start ? static_cast<std::int8_t>(a) : first[pi];
          order.push_back(q);
        }
      }
    }
  }

  // Robot `who`'s cost of padded cell `c`: distance plus weight (unreachable: infinite).
  double cost(std::size_t c, int who) const {
    const std::int32_t d = m_dist[static_cast<std::size_t>(who)][c];
    return d == kFar ? std::numeric_limits<double>::infinity()
                     : d + m_weight[static_cast<std::size_t>(who)];
  }

  // The robot of least cost for padded cell `c` (ties to the lower index).
  int owner(std::size_t c, int n) const {
    int best = 0;
    double best_cost = cost(c, 0);
    for (int j = 1; j < n; ++j) {
      const double cj = cost(c, j);
      if (cj < best_cost) {
        best_cost = cj;
        best = j;
      }
    }
    return best;
  }

  // The claim weights: kBalanceRounds rounds from zero, each moving a robot's weight up by its
  // share of uncovered cells above the mean (relative to the mean), down when below.
  template <class State>
  void balance(const State& state, int n) {
    std::fill(m_weight.begin(), m_weight.end(), 0.0);
    m_uncovered.clear();
    for (const std::int32_t p : m_cells) {
      if (state.visits[static_cast<std::size_t>(p)] == 0) m_uncovered.push_back(p);
    }
    if (n < 2 || m_uncovered.empty()) return;
    const double mean = static_cast<double>(m_uncovered.size()) / n;
    for (int round = 0; round < kBalanceRounds; ++round) {
      std::fill(m_claimed.begin(), m_claimed.end(), 0);
      for (const std::int32_t p : m_uncovered) {
        ++m_claimed[static_cast<std::size_t>(owner(static_cast<std::size_t>(p), n))];
      }
      for (int j = 0; j < n; ++j) {
        const auto ju = static_cast<std::size_t>(j);
        m_weight[ju] += kBalanceRate * (m_claimed[ju] - mean) / mean;
      }
    }
  }

  template <class State>
  int claimed_digit(const State& state, int i, int n) const {
    const auto& dist = m_dist[static_cast<std::size_t>(i)];
    const auto& first = m_first[static_cast<std::size_t>(i)];
    int digit = 0, nearest = 0;
    std::int32_t digit_dist = kFar;
    int digit_open = 5;
    for (const std::int32_t p : m_order[static_cast<std::size_t>(i)]) {
      const auto pi = static_cast<std::size_t>(p);
      if (dist[pi] > digit_dist) break;  // past the nearest claimed cells
      if (state.visits[pi] != 0) continue;
      const int move = 1 + first[pi];
      if (nearest == 0) nearest = move;
      if (owner(pi, n) != i) continue;
      int open = 0;
      for (int a = 0; a < 4; ++a) {
        const auto qi =
            static_cast<std::size_t>(p + env::kActionDRow[a] * m_stride + env::kActionDCol[a]);
        open += m_target[qi] && state.visits[qi] == 0;
      }
      if (open < digit_open) {
        digit = move;
        digit_dist = dist[pi];
        digit_open = open;
      }
    }
    return digit != 0 ? digit : nearest;
  }

  int m_delta;
  std::int32_t m_stride = 0;
  std::vector<std::uint8_t> m_target;              ///< per padded cell: a target cell
  std::vector<std::int32_t> m_cells;               ///< padded indices of the target cells
  std::vector<std::int32_t> m_uncovered;           ///< padded indices of the uncovered ones
  std::vector<std::vector<std::int32_t>> m_dist;   ///< per robot, per padded cell: BFS moves
  std::vector<std::vector<std::int8_t>> m_first;   ///< per robot, per padded cell: first move
  std::vector<std::vector<std::int32_t>> m_order;  ///< per robot: reached cells in BFS order
  std::vector<double> m_weight;                    ///< per robot: claim weight w_i
  std::vector<int> m_claimed;                      ///< per robot: uncovered cells claimed
  std::vector<int> m_digit;                        ///< per robot: the claimed direction digit
  int m_layout = 0;  ///< layout the target cells are of (worlds with layout_index())
};

}  // namespace fieldcov::learner::reference
