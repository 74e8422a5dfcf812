#pragma once
// The `sweep` subcommand: its options and its dispatch, added to the command line by
// app/main.cpp beside the other subcommands.
//
//   fieldcov sweep SWEEP.toml [--jobs J] [--out DIR] [--overwrite] [--quiet] [--shard K/N|slurm]
//   fieldcov sweep merge DIR [--sweep SWEEP.toml] [--quiet]
//   fieldcov sweep status DIR [--sweep SWEEP.toml]
//   mpirun -np P fieldcov sweep SWEEP.toml ...   (study/mpi_sweep.h)
#include <CLI/CLI.hpp>

#include "study/status.h"
#include "study/sweep.h"

namespace fieldcov::app {

struct SweepCommand {
  study::SweepOptions options;
  std::string shard;                 ///< --shard as given ("" = none)
  study::FolderOptions folder;       ///< merge / status
  CLI::App* merge = nullptr;
  CLI::App* status = nullptr;

  /// Adds `sweep` to `app`; the options are filled into this object when the line is parsed.
  CLI::App* add(CLI::App& app);
  /// Runs the parsed `sweep`; returns its exit status (throws core::InputError for bad input).
  int run();
};

}  // namespace fieldcov::app
