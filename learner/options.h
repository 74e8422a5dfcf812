#pragma once
// The learner's options beyond the paper (LearnerOptions), the named configurations (`paper`,
// `tuned`), and the one mapping from a scenario's [learner] section and the user's explicit
// settings to them, used by every command that trains (train, sweep, paper).
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/scenario.h"
#include "learner/qtable.h"

namespace fieldcov::learner {

/// The learner's variations beyond the paper (the paper's configuration: all defaults). Every
/// field is a documented option of docs/tuned-learner.md; tuned_options() is the measured best.
struct LearnerOptions {
  /// What a robot's state is: the paper's observation window, the authors' location-based
  /// variant (the robot's cell), or the window plus a coarse direction to uncovered cells (the
  /// nearest one, or the nearest one the robot claims; the claimed design's prior, heuristic
  /// bonus and balance are constants of that design, ClaimedDirectionKeys).
  StateDesign state = StateDesign::Observation;
  /// ObservationDirection only: the direction digit is 0 while an uncovered cell is within
  /// delta moves (the window already shows it); false: always give the direction.
  bool direction_beyond_window = true;
  /// Value of every action of a state seen for the first time (0: the paper's defaultdict).
  /// Above the values tried actions settle at, it makes untried actions preferred.
  double q_init = 0.0;
  /// Floor of the decayed epsilon during training (0: none, the paper).
  double epsilon_min = 0.0;
  /// Exploration probability of the evaluation episode after training (0: greedy). A greedy
  /// policy can cycle forever; a small epsilon breaks deterministic deadlocks.
  double eval_epsilon = 0.0;
  /// Hyperparameters replacing the scenario's [learner] values when set.
  std::optional<double> alpha, gamma, epsilon, decay;
  std::optional<int> episodes;

  /// True when nothing differs from the paper's loop (run_episode / train<Cells>).
  bool paper_loop() const {
    return state == StateDesign::Observation && q_init == 0.0 && epsilon_min == 0.0 &&
           eval_epsilon == 0.0;
  }
  /// `spec` with the set hyperparameters replaced.
  core::LearnerSpec apply(core::LearnerSpec spec) const {
    if (alpha) spec.alpha = *alpha;
    if (gamma) spec.gamma = *gamma;
    if (epsilon) spec.epsilon = *epsilon;
    if (decay) spec.decay = *decay;
    if (episodes) spec.episodes = *episodes;
    return spec;
  }
};

/// The paper's configuration (all defaults), named for symmetry with tuned_options().
inline LearnerOptions paper_options() { return {}; }

/// The `tuned` configuration: the measured best of docs/tuned-learner.md.
LearnerOptions tuned_options();

/// The named learner configurations (`--learner`, the sweep axis `learner`).
enum class LearnerName : std::uint8_t {
  Paper,  ///< the paper's learner; learner.state picks its state design
  Tuned,  ///< tuned_options(): the claimed-direction state, its prior and bonus, α, γ, episodes
          ///< (learner.state = "observation+claimed-incremental" picks the incremental claims)
};

/// "paper" or "tuned".
const char* learner_name(LearnerName name);
/// Parses "paper" / "tuned"; nullopt otherwise.
std::optional<LearnerName> parse_learner_name(std::string_view text);

/// The learner's options for a run: the named configuration, with the paper's learner taking its
/// state design from the scenario's learner.state, and with every hyperparameter the user set
/// explicitly (`explicit_keys`: dotted keys such as "learner.alpha", from --set, --episodes or a
/// sweep's [vary] / [set]) left to the scenario instead of the named configuration.
LearnerOptions learner_options(const core::LearnerSpec& spec, LearnerName name,
                               std::span<const std::string> explicit_keys = {});

}  // namespace fieldcov::learner
