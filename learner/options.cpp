#include "learner/qlearning.h"

namespace fieldcov::learner {

LearnerOptions tuned_options() {
  LearnerOptions o;
  o.state = StateDesign::ObservationClaimed;
  o.alpha = 0.02;
  o.gamma = 0.8;
  o.episodes = 3000;
  return o;
}

}  // namespace fieldcov::learner
