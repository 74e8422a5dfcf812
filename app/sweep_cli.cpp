#include "app/sweep_cli.h"

#include "app/progress.h"

namespace fieldcov::app {

CLI::App* SweepCommand::add(CLI::App& app) {
  study::SweepOptions& o = options;
  auto* sweep = app.add_subcommand("sweep", "many trials (configurations x seeds), one table");
  sweep->add_option("sweep_file", o.path, "sweep file (.toml, see study/README.md)")->required();
  sweep->add_option("--jobs", o.jobs, "worker threads (results do not depend on it)");
  sweep->add_option("--out", o.out,
                    "output folder (default sweeps/<sweep-file-stem>/); a rerun into it resumes");
  sweep->add_flag("--overwrite", o.overwrite,
                  "replace the run the output folder holds (its files are removed first; "
                  "other files are kept)");
  sweep->add_flag("--quiet", o.quiet, "no progress bar, no table on stdout");
  return sweep;
}

int SweepCommand::run() {
  options.progress = !options.quiet && Progress::stderr_is_terminal();
  return study::run_sweep(options);
}

}  // namespace fieldcov::app
