#include "app/run_files.h"

#include "app/format.h"
#include "core/io.h"

namespace fieldcov::app {

std::string episodes_csv(std::span<const env::EpisodeStats> episodes, bool turning) {
  std::string out =
      "episode,steps,reward,epsilon,covered,free,q_states,sim_time_s,collisions,energy_j";
  out += turning ? ",turn_time_s,turn_energy_j\n" : "\n";
  for (const auto& e : episodes) {
    out += std::to_string(e.episode) + "," + std::to_string(e.steps) + "," + fmt_double(e.reward) +
           "," + fmt_double(e.epsilon) + "," + std::to_string(e.covered) + "," +
           std::to_string(e.target) + "," + std::to_string(e.q_states) + ",";
    if (e.physics) {
      out += fmt_double(e.sim_time_s) + "," + std::to_string(e.collisions) + "," +
             fmt_double(e.energy_j);
    } else {
      out += ",";
    }
    if (turning) {
      out += ',';
      out += fmt_double(e.turn_time_s);
      out += ',';
      out += fmt_double(e.turn_energy_j);
    }
    out += '\n';
  }
  return out;
}

void write_train_files(const std::string& dir, std::span<const env::EpisodeStats> episodes,
                       const learner::AnyQTable& table, const TrainSummary& summary) {
  const bool turning = summary.physics && summary.physics->turning;
  core::write_file_atomic(dir + "/episodes.csv", episodes_csv(episodes, turning));
  learner::save_qtable(table, dir + "/qtable.bin");
  if (summary.study) {
    core::write_file_atomic(dir + "/coverage.csv",
                            coverage_csv(*summary.study, summary.physics.has_value()));
  }
  core::write_file_atomic(dir + "/summary.json", summary_json_text(summary));
}

void write_eval_files(const std::string& dir, std::span<const env::EpisodeStats> episodes,
                      const EvalSummary& summary) {
  const bool turning = summary.physics && summary.physics->turning;
  core::write_file_atomic(dir + "/episodes.csv", episodes_csv(episodes, turning));
  if (summary.study) {
    core::write_file_atomic(dir + "/coverage.csv",
                            coverage_csv(*summary.study, summary.physics.has_value()));
  }
  core::write_file_atomic(dir + "/summary.json", summary_json_text(summary));
}

}  // namespace fieldcov::app
