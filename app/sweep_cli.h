#pragma once
// The `sweep` subcommand: its options and its dispatch, added to the command line by
// app/main.cpp beside the other subcommands.
#include <CLI/CLI.hpp>

#include "study/sweep.h"

namespace fieldcov::app {

struct SweepCommand {
  study::SweepOptions options;

  /// Adds `sweep` to `app`; the options are filled into this object when the line is parsed.
  CLI::App* add(CLI::App& app);
  /// Runs the parsed `sweep`; returns its exit status (throws core::InputError for bad input).
  int run();
};

}  // namespace fieldcov::app
