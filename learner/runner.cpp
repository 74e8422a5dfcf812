#include "learner/runner.h"

namespace fieldcov::learner {

TrainOptions make_train_options(const core::LearnerSpec& spec, LearnerName name,
                                std::span<const std::string> explicit_keys, std::uint64_t seed,
                                std::int64_t greedy_max_steps) {
  TrainOptions options;
  options.variant = learner_options(spec, name, explicit_keys);
  options.learner = options.variant.apply(spec);
  options.seed = seed;
  options.greedy_max_steps = greedy_max_steps;
  return options;
}

TableOneFigures table_one_figures(const std::vector<EpisodeStats>& episodes) {
  TableOneFigures f;
  f.long_run = episodes.size() > 500;
  double after = 0.0;
  int after_n = 0;
  for (const EpisodeStats& e : episodes) {
    f.steps_max = std::max(f.steps_max, e.steps);
    f.steps_min = f.steps_min == 0 ? e.steps : std::min(f.steps_min, e.steps);
    if (!f.long_run || e.episode > 500) {
      after += static_cast<double>(e.steps);
      ++after_n;
    }
  }
  f.steps_avg_after_500 = after_n > 0 ? after / after_n : 0.0;
  return f;
}

}  // namespace fieldcov::learner
