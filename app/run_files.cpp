#include "app/run_files.h"

#include "app/format.h"
#include "core/io.h"

namespace fieldcov::app {

std::string episodes_csv(std::span<const env::EpisodeStats> episodes) {
  std::string out =
      "episode,steps,reward,epsilon,covered,free,q_states,sim_time_s,collisions,energy_j\n";
  for (const auto& e : episodes) {
    out += std::to_string(e.episode) + "," + std::to_string(e.steps) + "," + fmt_double(e.reward) +
           "," + fmt_double(e.epsilon) + "," + std::to_string(e.covered) + "," +
           std::to_string(e.target) + "," + std::to_string(e.q_states) + ",";
    if (e.physics) {
      out += fmt_double(e.sim_time_s) + "," + std::to_string(e.collisions) + "," +
             fmt_double(e.energy_j) + "\n";
    } else {
      out += ",,\n";
    }
  }
  return out;
}

void write_train_files(const std::string& dir, std::span<const env::EpisodeStats> episodes,
                       const learner::AnyQTable& table, const TrainSummary& summary) {
  core::write_file_atomic(dir + "/episodes.csv", episodes_csv(episodes));
  learner::save_qtable(table, dir + "/qtable.bin");
  if (summary.study) {
    core::write_file_atomic(dir + "/coverage.csv",
                            coverage_csv(*summary.study, summary.physics.has_value()));
  }
  core::write_file_atomic(dir + "/summary.json", summary_json_text(summary));
}

void write_eval_files(const std::string& dir, std::span<const env::EpisodeStats> episodes,
                      const EvalSummary& summary) {
  core::write_file_atomic(dir + "/episodes.csv", episodes_csv(episodes));
  if (summary.study) {
    core::write_file_atomic(dir + "/coverage.csv",
                            coverage_csv(*summary.study, summary.physics.has_value()));
  }
  core::write_file_atomic(dir + "/summary.json", summary_json_text(summary));
}

}  // namespace fieldcov::app
