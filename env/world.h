#pragma once
// What a coverage world is, as C++20 concepts: the one interface the learner's loops, the key
// makers, the baselines, the study and the video recorder are written against. GridWorld,
// PhysicsCoverageWorld, app::LayoutCycle and the recorder's world satisfy it (static_assert next
// to each). A type that does not fit is refused at the call with the requirement it misses.
//
// The concept is split into parts so that a compiler message names the part that failed
// (EpisodeWorld: reset / step / is_done; CoverageCounts: covered / target_cells; ...).
#include <concepts>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/scenario.h"
#include "discretizer/grid_map.h"
#include "discretizer/observation.h"
#include "env/actions.h"

namespace fieldcov::env {

/// Fixed sizes: robots, observation radius delta (cells), actions per robot (4 or 8).
template <class W>
concept TeamShape = requires(const W& w) {
  { w.robots() } -> std::convertible_to<int>;
  { w.delta() } -> std::convertible_to<int>;
  { w.actions() } -> std::convertible_to<int>;
};

/// An episode: a mutable State apart from the fixed world; reset, one joint step (one action
/// per robot in, one reward per robot out, true when every target cell is covered), done.
template <class W>
concept EpisodeWorld = requires(const W& w, typename W::State& s, std::span<const Action> a,
                                std::span<double> r) {
  typename W::State;
  requires std::default_initializable<typename W::State>;
  { w.reset(s) } -> std::same_as<void>;
  { w.step(s, a, r) } -> std::same_as<bool>;
  { w.is_done(std::as_const(s)) } -> std::convertible_to<bool>;
};

/// Coverage counts: target (reachable free) cells, and how many of them a state has covered.
template <class W>
concept CoverageCounts = requires(const W& w, const typename W::State& s) {
  { w.target_cells() } -> std::convertible_to<int>;
  { w.covered(s) } -> std::convertible_to<int>;
};

/// The field as cells: the map, the target mask (per map cell), and the padded indexing the
/// state's per-cell arrays use (stride, to_padded), and each robot's map cell.
template <class W>
concept CellField = requires(const W& w, const typename W::State& s, core::Cell c) {
  { w.map() } -> std::convertible_to<const discretizer::GridMap&>;
  { w.target_mask() } -> std::convertible_to<const std::vector<std::uint8_t>&>;
  { w.stride() } -> std::convertible_to<int>;
  { w.to_padded(c) } -> std::convertible_to<std::int32_t>;
  { w.cell_of(s, 0) } -> std::convertible_to<core::Cell>;
  { s.visits[std::size_t{0}] } -> std::convertible_to<std::int32_t>;  // per padded cell
};

/// A robot's observation packed into a key of W words for key cells `Cells` (checked for the
/// one-word key of radius 1; the same member template serves every radius).
template <class W>
concept Observing = requires(const W& w, const typename W::State& s) {
  {
    w.template observe<1, discretizer::key_cells(1)>(s, 0)
  } -> std::same_as<discretizer::ObsKey<1>>;
};

/// A coverage world: everything the learner, the key makers and the baselines use.
template <class W>
concept CoverageWorld =
    TeamShape<W> && EpisodeWorld<W> && CoverageCounts<W> && CellField<W> && Observing<W>;

/// A world that also reports physics metrics per state (PhysicsCoverageWorld, or a layout cycle
/// of it): simulated time, contacts, energy, failed primitives.
template <class W>
concept MetricWorld = CoverageWorld<W> && requires(const W& w, const typename W::State& s) {
  { w.metrics(s).sim_time_s } -> std::convertible_to<double>;
  { w.metrics(s).collisions } -> std::convertible_to<std::int64_t>;
  { w.metrics(s).energy_j } -> std::convertible_to<double>;
  { w.metrics(s).failed_primitives } -> std::convertible_to<std::int64_t>;
};

}  // namespace fieldcov::env
