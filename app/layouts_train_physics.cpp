#include "app/layouts.h"
#include "learner/designs.h"

// Training across layouts in the physics world (own translation unit: see app/layouts.h).
namespace fieldcov::app {

learner::TrainResult train_on_layouts(const LayoutCycle<env::PhysicsCoverageWorld>& cycle,
                                      const learner::TrainOptions& options,
                                      learner::AnyQTable& table,
                                      const learner::EpisodeCallback& on_episode) {
  return learner::train_table(cycle, options, table, on_episode);
}

}  // namespace fieldcov::app
