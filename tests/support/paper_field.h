#pragma once
// The paper's field as inline TOML, and small helpers shared by the tests.
#include <string>

#include "core/scenario.h"

namespace fieldcov::testing {

/// The bundled default scenario (scenarios/paper-12x12.toml), loaded from the source tree.
inline core::Scenario paper_scenario() {
  return core::load_scenario(std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/paper-12x12.toml");
}

/// A scenario from an inline map; `extra` is appended TOML (other sections).
inline core::Scenario map_scenario(const std::string& map, const std::string& extra = "") {
  const std::string text = "name = \"test\"\n[field]\nmap = \"\"\"\n" + map + "\"\"\"\n" + extra;
  return core::load_scenario_string(text, "test.toml");
}

}  // namespace fieldcov::testing
