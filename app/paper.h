#pragma once
// `fieldcov paper`: the paper's experiments in one command. Table I (N = 1..5, delta = 2) and
// Table II (delta = 1, 2, 3 with N = 3) with the paper's hyperparameters over K seeds, beside the
// authors' own numbers (docs/rules.md), the lower bounds and the three baselines;
// figures like the paper's Fig. 3 and 5 (learning curves, mean over seeds with a min-max band)
// and Fig. 4 and 6 (coverage maps by robot of the final greedy episode of seed 1).
#include <cstdint>
#include <string>

namespace fieldcov::core {
struct Scenario;
}

namespace fieldcov::app {

/// One result of the authors' own result files (docs/rules.md): max, min and
/// average after episode 500 of the joint steps per training episode.
struct PaperRow {
  int robots, delta;
  double max, min, avg;
};

/// The authors' row for `robots` and `delta` on their field, or nullptr when `scenario` is not
/// the paper's field or they published no such run.
const PaperRow* paper_row(const core::Scenario& scenario, int robots, int delta);

/// Options of `fieldcov paper`.
struct PaperOptions {
  std::string scenario = "scenarios/paper-12x12.toml";  ///< the paper's field
  std::string world = "grid";                           ///< "grid" or "physics"
  int seeds = 5;                                        ///< exploration seeds 1..K per run
  int jobs = 1;               ///< worker threads (results do not depend on it)
  std::string out = "paper";  ///< output folder
  bool quiet = false;         ///< no progress bar
  bool overwrite = false;     ///< --overwrite: replace the run the folder holds
  /// --resume DIR (out = DIR): continue the interrupted run there, taking its finished trials
  bool resume = false;
};

/// Runs the experiments and writes DIR/tables.md, DIR/runs.csv, fig3-robots.png/.svg,
/// fig5-delta.png/.svg, fig4-coverage-N<n>.png and fig6-coverage-d<d>.png. Returns the exit
/// status; bad options throw core::InputError. Each training run is kept in the folder as it
/// ends (app/paper_trial.h) until the whole run is complete; SIGINT / SIGTERM stop it with an
/// interrupted run.json and exit 130 / 143, and `resume` continues it from the trials kept.
int cmd_paper(const PaperOptions& options);

}  // namespace fieldcov::app
