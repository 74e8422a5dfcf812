#pragma once
// The one table of state designs. Everything that runs a Q-table (training, evaluation, layout
// cycling, videos, the study) goes from a runtime table (radius, action count, state design) to
// the compile-time loops through with_design() below, which walks this table once.
//
// Adding a state design:
//   1. its enum value and `learner.state` name: core/scenario.h (LearnerState, kLearnerStateNames);
//   2. its key maker in learner/state_keys.h (the KeyMaker concept: kDesign, kLayout, prepare,
//      key; a constructor from (world, LearnerOptions) if it needs either);
//   3. one entry in KeyMakers below;
//   4. tests (tests/learner/variants_test.cpp), and its row of docs/scenario-format.md.
// The scenario loader, qtable.bin (header field and key checks), summary.json, `train`, `eval`,
// `sweep`, `paper`, videos and layout cycling then take it from here.
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include "core/error.h"
#include "discretizer/observation.h"
#include "env/world.h"
#include "learner/qlearning.h"
#include "learner/qtable.h"
#include "learner/state_keys.h"

namespace fieldcov::learner {

/// THE TABLE: the key maker of every state design, for the key cells `Cells` of a radius.
template <int Cells>
using KeyMakers = std::tuple<ObservationKeys<Cells>, LocationKeys, DirectionKeys<Cells>,
                             ClaimedDirectionKeys<Cells>, IncrementalClaimedKeys<Cells>>;

/// Number of state designs.
inline constexpr std::size_t kStateDesigns = std::tuple_size_v<KeyMakers<1>>;
static_assert(kStateDesigns == core::kLearnerStateNames.size(),
              "every learner.state name has a key maker in KeyMakers, and back");

namespace detail {
// f(std::type_identity<Keys>{}) for the key maker of `design`, searched from entry I on.
template <int Cells, std::size_t I, typename F>
auto visit_design_from(StateDesign design, F& f) {
  using Keys = std::tuple_element_t<I, KeyMakers<Cells>>;
  static_assert(Keys::kDesign == static_cast<StateDesign>(I),
                "KeyMakers lists the designs in StateDesign order");
  if constexpr (I + 1 == kStateDesigns) {
    FIELDCOV_ASSERT(design == Keys::kDesign);
    return f(std::type_identity<Keys>{});
  } else {
    if (design == Keys::kDesign) return f(std::type_identity<Keys>{});
    return visit_design_from<Cells, I + 1>(design, f);
  }
}

template <std::size_t I = 0>
constexpr KeyLayout key_layout_from(StateDesign design) {
  using Keys = std::tuple_element_t<I, KeyMakers<1>>;
  if constexpr (I + 1 == kStateDesigns) {
    return Keys::kLayout;
  } else {
    return design == Keys::kDesign ? Keys::kLayout : key_layout_from<I + 1>(design);
  }
}
}  // namespace detail

/// f(std::type_identity<Keys>{}) with the key maker type of `design` (for key cells `Cells`).
template <int Cells = 1, typename F>
auto visit_design(StateDesign design, F&& f) {
  return detail::visit_design_from<Cells, 0>(design, f);
}

/// What the words of a key of `design` hold.
constexpr KeyLayout key_layout(StateDesign design) { return detail::key_layout_from(design); }

/// Key width in 64-bit words of a table of `design` for radius `delta`: 1, 2, 4 or 8.
constexpr int state_key_words(int delta, StateDesign design) {
  switch (key_layout(design)) {
    case KeyLayout::Cell:
      return 1;
    case KeyLayout::WindowDigit: {
      const int need = window_words(delta) + 1;  // the digit word
      return need <= 1 ? 1 : need <= 2 ? 2 : need <= 4 ? 4 : 8;
    }
    case KeyLayout::Window:
      break;
  }
  return discretizer::key_words(delta);
}

/// The key maker `Keys` for `world` with the learner's options (those that take them).
template <class Keys, env::CoverageWorld World>
Keys make_keys(const World& world, const LearnerOptions& variant) {
  if constexpr (std::is_constructible_v<Keys, const World&, const LearnerOptions&>) {
    return Keys(world, variant);
  } else if constexpr (std::is_constructible_v<Keys, const World&>) {
    return Keys(world);
  } else {
    return Keys{};
  }
}

/// Calls f(table of the right width and action count, key maker of the table's design made for
/// `world`): the pair run_episode_with<Keys, ...> needs to run `table` with the states it holds.
/// The one dispatch over (radius, actions, state design).
template <env::CoverageWorld World, typename F>
auto with_design(const World& world, AnyQTable& table, const LearnerOptions& variant, F&& f) {
  FIELDCOV_ASSERT(table_delta(table) == world.delta());
  FIELDCOV_ASSERT(table_actions(table) == world.actions());
  return with_delta(world.delta(), [&](auto delta) {
    constexpr int kDelta = decltype(delta)::value;
    constexpr int kCells = discretizer::key_cells(kDelta);
    return visit_design<kCells>(table_design(table), [&](auto keys_type) {
      using Keys = typename decltype(keys_type)::type;
      static_assert(KeyMaker<Keys, World>);
      constexpr int W = state_key_words(kDelta, Keys::kDesign);
      Keys keys = make_keys<Keys>(world, variant);
      return world.actions() == 4 ? f(std::get<QTable<W, 4>>(table), keys)
                                  : f(std::get<QTable<W, 8>>(table), keys);
    });
  });
}

/// Trains `table` on `world` (any CoverageWorld: a world, a layout cycle). options.variant picks
/// the loop: the paper's exactly when variant.paper_loop(), else the variant's state design (a
/// fresh `table` of another design is replaced by an empty one of variant.state) with new rows
/// at variant.q_init.
template <env::CoverageWorld World>
TrainResult train_table(const World& world, const TrainOptions& options, AnyQTable& table,
                        const EpisodeCallback& on_episode = {}) {
  FIELDCOV_ASSERT(table_actions(table) == world.actions());
  const bool paper = options.variant.paper_loop();
  if (paper) {
    FIELDCOV_ASSERT(table_design(table) == StateDesign::Observation);
  } else if (table_design(table) != options.variant.state) {
    FIELDCOV_ASSERT(table_states(table) == 0);  // a fresh table of the other design
    table = make_qtable(world.delta(), world.actions(), options.variant.state);
  }
  return with_design(world, table, options.variant, [&](auto& q, auto& keys) {
    using Keys = std::decay_t<decltype(keys)>;
    // The paper's loop runs observation tables only: compiled for that design alone.
    if constexpr (Keys::kDesign == StateDesign::Observation) {
      if (paper) {
        // The paper's loop, exactly as before the variants existed: zero rows, and the
        // hyperparameters of the variant applied (none for the paper's configuration).
        TrainOptions plain = options;
        plain.learner = options.variant.apply(options.learner);
        plain.variant = {};
        return train_with<Keys, false>(world, q, plain, keys, on_episode);
      }
    }
    return train_with<Keys, true>(world, q, options, keys, on_episode);
  });
}

/// One episode of `table` on `world` without updates at exploration `epsilon`, with the keys of
/// the table's design (variant.direction_beyond_window is read by ObservationDirection tables).
template <env::CoverageWorld World>
EpisodeStats evaluate_table(const World& world, AnyQTable& table, core::Rng& rng, double epsilon,
                            std::int64_t max_steps, const LearnerOptions& variant = {}) {
  EpisodeParams p;
  p.epsilon = epsilon;
  p.learn = false;
  p.max_steps = max_steps;
  return with_design(world, table, variant, [&](auto& q, auto& keys) {
    typename World::State state;
    return run_episode_with<std::decay_t<decltype(keys)>, false>(world, q, state, rng, p, keys);
  });
}

/// The greedy episode of `table` on `world`: epsilon 0, no updates (and no random draws).
template <env::CoverageWorld World>
EpisodeStats greedy_table(const World& world, AnyQTable& table, std::int64_t max_steps) {
  core::Rng unused(0, "greedy");  // epsilon 0 draws nothing
  return evaluate_table(world, table, unused, 0.0, max_steps);
}

/// An episode of uniformly random joint steps on `world` (epsilon 1 on an empty table).
template <env::CoverageWorld World>
EpisodeStats random_table(const World& world, core::Rng& rng, std::int64_t max_steps) {
  AnyQTable empty = make_qtable(world.delta(), world.actions());
  return evaluate_table(world, empty, rng, 1.0, max_steps);
}

}  // namespace fieldcov::learner
