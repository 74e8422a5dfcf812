#include "app/report.h"

#include "app/format.h"
#include "app/paper.h"

namespace fieldcov::app {

namespace {

std::string table_one_line(const TrainSummary& s) {
  return fmt_printf(
      "%s  %s  N=%d delta=%d seed=%llu  episodes %d: max %lld  min %lld  %s %.1f"
      "  greedy %s  (bounds %lld counting, %lld parity)\n",
      s.scenario.c_str(), s.world.c_str(), s.robots, s.delta,
      static_cast<unsigned long long>(s.seed), s.episodes, static_cast<long long>(s.steps_max),
      static_cast<long long>(s.steps_min), s.long_run ? "avg after ep. 500" : "avg",
      s.steps_avg_after_500,
      s.final_greedy_steps   ? std::to_string(*s.final_greedy_steps).c_str()
      : s.final_greedy_cycle ? fmt_printf("cycles after %lld joint steps",
                                          static_cast<long long>(s.final_greedy_cycle->after))
                                   .c_str()
                             : "did not finish",
      static_cast<long long>(s.bound_counting), static_cast<long long>(s.bound_parity));
}

// The paper's row under this run's, aligned with the run's numbers.
std::string paper_line(const TrainSummary& s, const core::Scenario& scenario) {
  const PaperRow* p = paper_row(scenario, s.robots, s.delta);
  if (!p) return "";
  return fmt_printf("%*s  paper (Table %s, grid):  max %.0f  min %.0f  avg after ep. 500 %.1f\n",
                    static_cast<int>(s.scenario.size() + s.world.size() + 2), "",
                    p->delta == 2 ? "I" : "II", p->max, p->min, p->avg);
}

// "N Q-table states", and with learner.max_states whether and when the table reached it.
std::string states_text(const TrainSummary& s) {
  std::string text = fmt_printf("%zu Q-table states", s.q_states);
  if (s.q_states_cap <= 0) return text;
  const auto cap = static_cast<long long>(s.q_states_cap);
  if (s.q_states_cap_episode) {
    return text + fmt_printf(
                      " (learner.max_states %lld reached in episode %d: later new states "
                      "were not learned)",
                      cap, *s.q_states_cap_episode);
  }
  return text + fmt_printf(" (learner.max_states %lld not reached)", cap);
}

std::string throughput_line(const TrainSummary& s, const std::string& dir) {
  const double t = s.train_seconds;
  if (s.physics) {
    // Integer robot-moves per robot, as printed since the physics world came.
    return fmt_printf("%.0f joint steps/s, %s; results in %s/\n",
                      t > 0 ? s.moves / s.robots / t : 0.0, states_text(s).c_str(), dir.c_str());
  }
  return fmt_printf("%.2f M robot-moves/s, %s; results in %s/\n", t > 0 ? s.moves / t / 1e6 : 0.0,
                    states_text(s).c_str(), dir.c_str());
}

std::string train_physics_line(const TrainSummary& s) {
  if (!s.physics) return "";
  const TrainPhysics& p = *s.physics;
  return fmt_printf(
      "physics: %.0f simulated s in %.1f s of training (real-time factor %.0f), %lld contact "
      "begins, %.0f J, %lld failed primitives\n",
      p.totals.sim_time_s, s.train_seconds, p.real_time_factor,
      static_cast<long long>(p.totals.collisions), p.totals.energy_j,
      static_cast<long long>(p.totals.failed_primitives));
}

std::string eval_steps_text(const EvalSummary& s) {
  const EvalAggregate& a = s.aggregate;
  if (a.completed == 0) return "";
  std::string out =
      fmt_printf(", steps mean %.1f (min %.0f, max %.0f), %.2fx the parity bound", *a.steps_mean,
                 *a.steps_min * 1.0, *a.steps_max * 1.0, *a.ratio_parity);
  // Over several layouts each episode has its own bound: none is named.
  if (!s.layouts) out += fmt_printf(" %lld", static_cast<long long>(s.bound_parity));
  return out;
}

std::string eval_physics_line(const EvalSummary& s) {
  if (!s.physics) return "";
  const EvalPhysics& p = *s.physics;
  return fmt_printf(
      "physics: %.1f simulated s, %.1f contact begins, %.1f J per episode; %lld failed "
      "primitives\n",
      p.sim_time_s_mean, p.collisions_mean, p.energy_j_mean,
      static_cast<long long>(p.failed_primitives));
}

}  // namespace

std::string train_report(const TrainSummary& s, const core::Scenario& scenario,
                         const std::string& dir) {
  return table_one_line(s) + paper_line(s, scenario) + throughput_line(s, dir) +
         train_physics_line(s);
}

std::string train_figures_line(const std::string& dir, bool figures) {
  if (!figures) return fmt_printf("figures: none (--no-figures); %s/summary.md\n", dir.c_str());
  return fmt_printf("figures: %s/learning-curve.png (.svg), %s/coverage.png, %s/summary.md\n",
                    dir.c_str(), dir.c_str(), dir.c_str());
}

std::string eval_report(const EvalSummary& s, const std::string& out) {
  std::string text = fmt_printf("%s on %s (%s)  N=%d delta=%d: %d/%d episodes completed",
                                s.policy.c_str(), s.scenario.c_str(), s.world.c_str(), s.robots,
                                s.delta, s.aggregate.completed, s.episodes);
  text += eval_steps_text(s);
  text += fmt_printf(", mean coverage %.1f%%\n", 100.0 * s.aggregate.coverage_mean);
  if (s.cycle) {
    text += fmt_printf(
        "%d of %d episodes stopped in a cycle (their whole state repeats): the first cycles "
        "after %lld joint steps, period %lld\n",
        s.cycle->episodes, s.episodes, static_cast<long long>(s.cycle->after),
        static_cast<long long>(s.cycle->period));
  }
  text += eval_physics_line(s);
  if (!out.empty()) text += fmt_printf("results in %s/\n", out.c_str());
  return text;
}

}  // namespace fieldcov::app
