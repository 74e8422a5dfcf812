#pragma once
// The paper's field as inline TOML, and small helpers shared by the tests.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"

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

/// The error message of loading scenario `text` (as "test.toml"); a test failure when it loads.
inline std::string load_error(const std::string& text) {
  try {
    core::load_scenario_string(text, "test.toml");
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return "";
}

}  // namespace fieldcov::testing
