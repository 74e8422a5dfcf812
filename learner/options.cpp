#include "learner/options.h"

#include <algorithm>

namespace fieldcov::learner {

LearnerOptions tuned_options() {
  LearnerOptions o;
  o.state = StateDesign::ObservationClaimed;
  o.alpha = 0.02;
  o.gamma = 0.8;
  o.episodes = 3000;
  return o;
}

const char* learner_name(LearnerName name) {
  return name == LearnerName::Tuned ? "tuned" : "paper";
}

std::optional<LearnerName> parse_learner_name(std::string_view text) {
  if (text == "paper") return LearnerName::Paper;
  if (text == "tuned") return LearnerName::Tuned;
  return std::nullopt;
}

LearnerOptions learner_options(const core::LearnerSpec& spec, LearnerName name,
                               std::span<const std::string> explicit_keys) {
  LearnerOptions o = name == LearnerName::Tuned ? tuned_options() : paper_options();
  auto set = [&](std::string_view key) {
    return std::find(explicit_keys.begin(), explicit_keys.end(), key) != explicit_keys.end();
  };
  // The paper's learner trains the scenario's state design; the tuned one is its own design, or
  // the incremental claims when learner.state (the scenario or --set) asks for them.
  if (name == LearnerName::Paper) o.state = spec.state;
  if (name == LearnerName::Tuned && spec.state == StateDesign::ObservationClaimedIncremental) {
    o.state = spec.state;
  }
  // What the user sets explicitly wins over the named configuration's hyperparameters.
  if (set("learner.alpha")) o.alpha.reset();
  if (set("learner.gamma")) o.gamma.reset();
  if (set("learner.epsilon")) o.epsilon.reset();
  if (set("learner.decay")) o.decay.reset();
  if (set("learner.episodes")) o.episodes.reset();
  return o;
}

}  // namespace fieldcov::learner
