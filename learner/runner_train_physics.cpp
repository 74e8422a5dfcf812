#include "learner/runner.h"

#include "learner/designs.h"

// Training in the physics world (own translation unit: see runner_train_grid.cpp).
namespace fieldcov::learner {

TrainResult train_physics(const env::PhysicsCoverageWorld& world, const TrainOptions& options,
                          AnyQTable& table, const EpisodeCallback& on_episode) {
  return train_table(world, options, table, on_episode);
}

}  // namespace fieldcov::learner
