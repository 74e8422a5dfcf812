#include "app/layouts.h"

namespace fieldcov::app {

void check_layouts(const core::Scenario& scenario, int layouts, const std::string& flag) {
  if (layouts < 1 || layouts > kMaxLayouts) {
    throw core::InputError({flag, 0, 0}, "layouts",
                           "a number of layouts in 1.." + std::to_string(kMaxLayouts),
                           std::to_string(layouts));
  }
  if (layouts > 1 && !scenario.field.has_random_layout()) {
    throw core::InputError::message(
        {scenario.source, 0, 0}, "field.random",
        "--layouts " + std::to_string(layouts) +
            " needs a generated layout: add a [field.random] section (obstacles = K, ...) to "
            "the scenario");
  }
}

}  // namespace fieldcov::app
