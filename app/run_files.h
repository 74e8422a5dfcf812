#pragma once
// The files of a run directory: episodes.csv, summary.json and (train) qtable.bin.
#include <span>
#include <string>

#include "app/summary.h"
#include "env/episode.h"
#include "learner/qtable.h"

namespace fieldcov::app {

/// episodes.csv: one row per episode; the physics columns are empty in the grid world. With
/// `turning` (summary.h, reports_turning) two more columns: turn_time_s, turn_energy_j.
std::string episodes_csv(std::span<const env::EpisodeStats> episodes, bool turning = false);

/// Writes train's episodes.csv, qtable.bin and summary.json into `dir`, in that order.
void write_train_files(const std::string& dir, std::span<const env::EpisodeStats> episodes,
                       const learner::AnyQTable& table, const TrainSummary& summary);

/// Writes eval's episodes.csv and summary.json into `dir`.
void write_eval_files(const std::string& dir, std::span<const env::EpisodeStats> episodes,
                      const EvalSummary& summary);

}  // namespace fieldcov::app
