#include "baselines/baseline.h"

namespace fieldcov::baselines {

namespace {

std::variant<FrontierPolicy, PlannerPolicy> make_policy(BaselineKind kind,
                                                        const PlannerOptions& planner) {
  if (kind == BaselineKind::Planner) return PlannerPolicy(planner);
  return FrontierPolicy();
}

}  // namespace

std::string_view baseline_name(BaselineKind kind) {
  return kind == BaselineKind::Planner ? "planner" : "frontier";
}

std::optional<BaselineKind> parse_baseline(std::string_view name) {
  if (name == "frontier") return BaselineKind::Frontier;
  if (name == "planner") return BaselineKind::Planner;
  return std::nullopt;
}

Baseline::Baseline(BaselineKind kind, PlannerOptions planner)
    : m_kind(kind), m_policy(make_policy(kind, planner)) {}

const Plan* Baseline::plan() const {
  const auto* p = std::get_if<PlannerPolicy>(&m_policy);
  return p != nullptr ? &p->plan() : nullptr;
}

env::EpisodeStats baseline_episode_grid(const env::GridWorld& world, BaselineKind kind,
                                            std::int64_t max_steps) {
  Baseline policy(kind);
  env::GridState state;
  return run_episode(world, policy, state, max_steps);
}

env::EpisodeStats baseline_episode_physics(const env::PhysicsCoverageWorld& world,
                                               BaselineKind kind, std::int64_t max_steps) {
  Baseline policy(kind);
  env::PhysicsCoverageState state;
  return run_episode(world, policy, state, max_steps);
}

}  // namespace fieldcov::baselines
