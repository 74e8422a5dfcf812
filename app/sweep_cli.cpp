#include "app/sweep_cli.h"

#include <cstdio>

#include "app/progress.h"
#include "core/error.h"
#include "study/mpi_sweep.h"
#include "study/shard.h"

namespace fieldcov::app {

CLI::App* SweepCommand::add(CLI::App& app) {
  study::SweepOptions& o = options;
  auto* sweep = app.add_subcommand(
      "sweep",
      "many trials (configurations x seeds), one table; under mpirun over MPI ranks; "
      "`sweep merge DIR`, `sweep status DIR` (docs/cluster.md)");
  sweep->add_option("sweep_file", o.path, "sweep file (.toml, see study/README.md)");
  sweep->add_option("--jobs", o.jobs,
                    "worker threads (per MPI rank under mpirun; results do not depend on it)");
  sweep->add_option("--out", o.out,
                    "output folder (default sweeps/<sweep-file-stem>/); a rerun into it resumes");
  sweep->add_flag("--overwrite", o.overwrite,
                  "replace the run the output folder holds (its files are removed first; "
                  "other files are kept)");
  sweep->add_flag("--quiet", o.quiet, "no progress bar, no table on stdout");
  sweep->add_option("--shard", shard,
                    "K/N: run only shard K of N (1 <= K <= N) of the trials into a folder shared "
                    "with the other shards; slurm: the shard of this Slurm array task "
                    "(SLURM_ARRAY_TASK_ID, _COUNT, _MIN, _STEP); `sweep merge` then writes the "
                    "results");
  sweep->require_subcommand(0, 1);

  merge = sweep->add_subcommand(
      "merge", "write results.csv, timings.csv and table.md of a sweep folder whose trials are "
               "all there (e.g. from --shard runs)");
  merge->add_option("dir", folder.dir, "the sweep's output folder")->required();
  merge->add_option("--sweep", folder.sweep_file,
                    "the sweep file (default: the one the folder's manifests record)");
  merge->add_flag("--quiet", folder.quiet, "no table on stdout");

  status = sweep->add_subcommand(
      "status", "how many trials of a sweep folder are done, failed and left, and the estimated "
                "time to finish");
  status->add_option("dir", folder.dir, "the sweep's output folder")->required();
  status->add_option("--sweep", folder.sweep_file,
                     "the sweep file (default: the one the folder's manifests record)");
  return sweep;
}

int SweepCommand::run() {
  if (merge->parsed()) return study::run_merge(folder);
  if (status->parsed()) return study::run_status(folder);
  if (options.path.empty()) {
    throw core::InputError({"sweep", 0, 0}, "sweep_file",
                           "a sweep file (fieldcov sweep SWEEP.toml), or `sweep merge DIR` / "
                           "`sweep status DIR`",
                           "none");
  }
  if (!shard.empty()) options.shard = study::parse_shard(shard);
  options.progress = !options.quiet && Progress::stderr_is_terminal();
  if (const std::optional<std::string> launcher = study::mpi_launched()) {
    if (study::mpi_built()) return study::run_sweep_mpi(options);
    std::fprintf(stderr,
                 "fieldcov: warning: started by an MPI launcher (%s) but built without MPI: "
                 "this process runs the sweep on its own threads\n",
                 launcher->c_str());
  }
  return study::run_sweep(options);
}

}  // namespace fieldcov::app
