#pragma once
// The lines `train` and `eval` print on stdout, as text built from their summaries (so a test
// can read them without running a command).
#include <string>

#include "app/summary.h"
#include "core/scenario.h"

namespace fieldcov::app {

/// train's result lines: the Table I style row, the paper's row when there is one, throughput
/// and the run directory, and (physics world) the simulation totals.
std::string train_report(const TrainSummary& s, const core::Scenario& scenario,
                         const std::string& dir);

/// train's last line: where the figures and summary.md are (`figures` false: --no-figures).
std::string train_figures_line(const std::string& dir, bool figures);

/// eval's result lines: episodes completed, steps and bound, coverage, (physics) per-episode
/// figures, and the output folder `out` ("" = none written).
std::string eval_report(const EvalSummary& s, const std::string& out);

}  // namespace fieldcov::app
