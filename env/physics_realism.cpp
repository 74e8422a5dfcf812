// PhysicsCoverageWorld's failures, communication and study metrics (issue 15, env/realism.h),
// apart from env/physics_world.cpp so that the drive and noise models there and these stay in
// their own files.
#include <algorithm>
#include <cmath>

#include "env/physics_world.h"

namespace fieldcov::env {

using discretizer::CellType;

void PhysicsCoverageWorld::reset_detail(PhysicsCoverageState& s) const {
  const auto n = static_cast<std::size_t>(m_robots);
  const std::size_t padded = m_static.size();
  s.study = {};
  s.study.path.assign(n, 0.0);
  s.study.idle.assign(n, 0);
  s.study_pos.resize(n);
  for (int i = 0; i < m_robots; ++i) s.study_pos[i] = s.physics->position(i);
  s.failed.assign(n, 0);
  s.failures = 0;
  s.lost = 0;
  s.wreck.clear();
  s.reach.clear();
  if (m_failure.enabled()) {
    // The episode's number: resets of this state before this one (the noise streams' count).
    m_failure.schedule(0, s.fail_at);  // the same in every episode (see GridWorld::reset_detail)
  } else {
    s.fail_at.assign(n, kNeverFails);
  }
  if (m_comm) {
    s.know.assign(n * padded, 0);
    for (std::size_t i = 0; i < n; ++i) s.know[i * padded + to_padded(s.true_cells[i])] = 1;
    communicate(s);
  } else {
    s.know.clear();
  }
  apply_failures(s);
  s.study.trace.push_back({s.steps, s.metrics.sim_time_s, covered(s)});
}

void PhysicsCoverageWorld::step_detail(PhysicsCoverageState& s) const {
  const std::size_t padded = m_static.size();
  for (int i = 0; i < m_robots; ++i) {
    if (!s.failed.empty() && s.failed[i]) continue;
    const physics::PrimitiveOutcome& out = s.last.robots[i];
    if (!out.arrived) {
      if (out.stalled) ++s.study.failures.stalled;
      if (out.timed_out) ++s.study.failures.timed_out;
    }
    if (out.end == out.origin) ++s.study.idle[i];
    const core::Point at = s.physics->position(i);
    s.study.path[i] += (at - s.study_pos[i]).norm();
    s.study_pos[i] = at;
    if (m_comm) {
      // What a robot knows covered: every cell it swept itself.
      std::uint8_t* know = s.know.data() + static_cast<std::size_t>(i) * padded;
      for (const core::Cell& c : out.swept) know[to_padded(c)] = 1;
      know[to_padded(out.end)] = 1;
    }
  }
  apply_failures(s);
  if (m_comm) communicate(s);
  s.study.trace.push_back({s.steps, s.metrics.sim_time_s, covered(s)});
}

void PhysicsCoverageWorld::apply_failures(PhysicsCoverageState& s) const {
  if (!m_failure.enabled()) return;
  bool any = false;
  for (int i = 0; i < m_robots; ++i) {
    if (s.failed[i] || s.fail_at[i] != s.steps) continue;
    s.failed[i] = 1;
    ++s.failures;
    if (s.wreck.empty()) s.wreck.assign(m_static.size(), 0);
    s.wreck[to_padded(s.true_cells[i])] = 1;
    any = true;
  }
  if (!any) return;
  const Recount left =
      recount_after_failure({s.visits, m_stride}, s.true_cells, s.failed, &s.reach);
  s.uncovered = left.uncovered;
  s.lost = left.lost;
  s.done = s.uncovered == 0;
}

void PhysicsCoverageWorld::communicate(PhysicsCoverageState& s) const {
  const double range = m_scenario.communication.range;
  const bool los = m_scenario.communication.line_of_sight;
  auto in_range = [&](int i, int j) {
    const core::Point a = s.physics->position(i), b = s.physics->position(j);
    if ((a - b).squaredNorm() > range * range) return false;
    return !los || !s.physics->segment_blocked(a, b);
  };
  std::vector<int> group;
  link_team(s.failed, in_range, group, s.study);
  std::vector<std::uint8_t> scratch;
  merge_knowledge(m_robots, m_static.size(), group, s.know, scratch, s.study.bytes);
}

void PhysicsCoverageWorld::apply_knowledge(const PhysicsCoverageState& s, int robot,
                                           std::span<CellType> out) const {
  const std::int32_t centre = to_padded(s.cells[robot]);
  const std::uint8_t* know = s.know.data() + static_cast<std::size_t>(robot) * m_static.size();
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (out[k] == CellType::Covered || out[k] == CellType::Uncovered) {
      out[k] = know[centre + m_window[k]] ? CellType::Covered : CellType::Uncovered;
    }
  }
}

}  // namespace fieldcov::env
