#pragma once
// `mpirun -np P fieldcov sweep SWEEP.toml --out DIR [--jobs J]`: one sweep over P MPI ranks.
//
// Rank 0 plans the sweep, opens the folder (core::RunDir, exclusive: as a threaded sweep, so a
// killed job rerun into the folder resumes), reads the finished trials, and hands out the
// others on demand: a rank asks for its next trial when one of its J threads is free, so slow
// and fast trials balance. Rank 0 computes too, with J threads of its own, while its main thread
// serves the requests. Every rank plans the sweep from the same files itself (each trial is
// sent as its index only) and sends back the text of the trial's file and its kept artifacts;
// rank 0 checks that the text is the trial's (same description, so the same sweep file,
// scenario and fieldcov version), writes every file and, at the end, results.csv, timings.csv
// and table.md: the same bytes as `sweep --jobs 1`.
//
// MPI is initialised only when the process was started by an MPI launcher (mpi_launched: the
// launcher's environment variables), never for a plain run; a binary built without MPI
// (FIELDCOV_MPI=OFF, or no MPI found) runs every process as a plain sweep.
#include <optional>
#include <string>

#include "study/shard.h"
#include "study/sweep.h"

namespace fieldcov::study {

/// Whether this binary was built with MPI (FIELDCOV_WITH_MPI).
bool mpi_built();

/// Whether an MPI launcher started this process, from its environment: OMPI_COMM_WORLD_SIZE
/// (Open MPI's mpirun), PMI_SIZE (MPICH's hydra, srun --mpi=pmi2), PMIX_RANK (srun --mpi=pmix).
/// Returns the variable that says so ("OMPI_COMM_WORLD_SIZE=3"), or nullopt.
std::optional<std::string> mpi_launched(const EnvReader& env = process_env);

/// Runs the sweep over MPI (see above): initialises MPI, runs this rank's part, finalises.
/// Rank 0 prints the summary and returns its exit status as run_sweep does, and throws its
/// errors (after MPI_Finalize); the other ranks print nothing and return 0 (a rank that cannot
/// plan the sweep says so through rank 0, which warns and goes on without it). Throws
/// core::InputError for --shard (a shard is a process of its own, not an MPI rank) and, in a
/// binary built without MPI, std::logic_error.
int run_sweep_mpi(const SweepOptions& options);

}  // namespace fieldcov::study
