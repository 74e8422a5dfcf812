#pragma once
// From a runtime table (AnyQTable: radius, action count, state design) to the compile-time loops:
// the key width, the key cells and the key maker of the table's design. Used by the runners
// (learner/runner.cpp) and by anything else that drives the learner's own episode loop (the
// video recorder in app/visuals.cpp).
#include <type_traits>
#include <utility>

#include "learner/qlearning.h"
#include "learner/qtable.h"
#include "learner/state_keys.h"

namespace fieldcov::learner {

// Runs f(table of the right width, constant key cells) for the world's radius.
template <class World, typename F>
decltype(auto) dispatch(const World& world, AnyQTable& table, F&& f) {
  FIELDCOV_ASSERT(table_delta(table) == world.delta());
  FIELDCOV_ASSERT(table_actions(table) == world.actions());
  return with_delta(world.delta(), [&](auto delta) {
    constexpr int kDelta = decltype(delta)::value;
    constexpr int W = discretizer::key_words(kDelta);
    constexpr auto cells = std::integral_constant<int, discretizer::key_cells(kDelta)>{};
    return world.actions() == 4 ? f(std::get<QTable<W, 4>>(table), cells)
                                : f(std::get<QTable<W, 8>>(table), cells);
  });
}

template <StateDesign D>
using DesignConstant = std::integral_constant<StateDesign, D>;

// Runs f(table of the width of `design`, constant key cells, constant design), with any design.
template <class World, typename F>
decltype(auto) dispatch_design(const World& world, AnyQTable& table, F&& f) {
  FIELDCOV_ASSERT(table_delta(table) == world.delta());
  FIELDCOV_ASSERT(table_actions(table) == world.actions());
  const StateDesign design = table_design(table);
  return with_delta(world.delta(), [&](auto delta) {
    constexpr int kDelta = decltype(delta)::value;
    constexpr auto cells = std::integral_constant<int, discretizer::key_cells(kDelta)>{};
    auto with = [&](auto d) {
      constexpr int W = state_key_words(kDelta, decltype(d)::value);
      return world.actions() == 4 ? f(std::get<QTable<W, 4>>(table), cells, d)
                                  : f(std::get<QTable<W, 8>>(table), cells, d);
    };
    switch (design) {
      case StateDesign::Observation:
        return with(DesignConstant<StateDesign::Observation>{});
      case StateDesign::Location:
        return with(DesignConstant<StateDesign::Location>{});
      case StateDesign::ObservationDirection:
        return with(DesignConstant<StateDesign::ObservationDirection>{});
      default:
        FIELDCOV_ASSERT(design == StateDesign::ObservationClaimed);
        return with(DesignConstant<StateDesign::ObservationClaimed>{});
    }
  });
}

// Calls f(keys) with the key maker of design D for `world`.
template <int Cells, StateDesign D, class World, typename F>
decltype(auto) with_keys(const World& world, const LearnerOptions& variant, F&& f) {
  if constexpr (D == StateDesign::Observation) {
    ObservationKeys<Cells> keys;
    return f(keys);
  } else if constexpr (D == StateDesign::Location) {
    LocationKeys keys;
    return f(keys);
  } else if constexpr (D == StateDesign::ObservationDirection) {
    DirectionKeys<Cells> keys(world, variant.direction_beyond_window);
    return f(keys);
  } else {
    ClaimedDirectionKeys<Cells> keys(world);
    return f(keys);
  }
}

/// Calls f(table of the right width, key maker of the table's design) for `world`: the pair
/// run_episode_with<Keys, ...> needs to run `table` with the states it was trained on.
template <class World, typename F>
decltype(auto) with_table_keys(const World& world, AnyQTable& table, const LearnerOptions& variant,
                               F&& f) {
  return dispatch_design(world, table, [&](auto& q, auto cells, auto d) {
    return with_keys<decltype(cells)::value, decltype(d)::value>(
        world, variant, [&](auto& keys) { return f(q, keys); });
  });
}

}  // namespace fieldcov::learner
