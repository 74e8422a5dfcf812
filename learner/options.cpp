#include "learner/qlearning.h"

namespace fieldcov::learner {

LearnerOptions tuned_options() {
  LearnerOptions o;
  o.state = StateDesign::ObservationDirection;
  o.direction_beyond_window = true;
  o.alpha = 0.05;
  o.gamma = 0.8;
  o.episodes = 2000;
  return o;
}

}  // namespace fieldcov::learner
