#pragma once
// `fieldcov bench`: throughput of training (both worlds), rendering and a train run's figures,
// printed as Markdown tables, on the benchmark scenes of app/bench_scenes.h.
#include <string>

#include "core/scenario.h"

namespace fieldcov::app {

/// The grid section: training throughput on the paper field, N = 3, delta 2 and 3.
void bench_grid(const core::Scenario& paper, bool quick);

/// The physics section: joint steps/s, real-time factor and the share of time outside
/// b2World::Step, on the paper field (N = 3 and 5) and a 64 x 64 m field with 32 robots.
void bench_physics(const core::Scenario& paper, bool quick);

/// The render section: frames/s at 640x640, seconds for an MP4, and the figures of a train run.
void bench_render(const core::Scenario& paper, bool quick);

/// The train-run section: what one `fieldcov train` process costs beyond its training loop
/// (start-up, writing the run directory, figures), measured on `fieldcov_binary` itself.
void bench_train_overhead(const std::string& scenario_path, const std::string& fieldcov_binary,
                          bool quick);

/// `fieldcov bench`.
int cmd_bench(const std::string& scenario, bool quick);

}  // namespace fieldcov::app
