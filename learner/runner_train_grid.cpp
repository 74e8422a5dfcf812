#include "learner/runner.h"

#include "learner/designs.h"

// Training in the grid world: its own translation unit, so the instantiations of every
// (radius, state design, action count) compile in parallel with the others.
namespace fieldcov::learner {

TrainResult train_grid(const env::GridWorld& world, const TrainOptions& options, AnyQTable& table,
                       const EpisodeCallback& on_episode) {
  return train_table(world, options, table, on_episode);
}

}  // namespace fieldcov::learner
