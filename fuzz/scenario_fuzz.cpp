// libFuzzer entry: the input is a scenario file (TOML, or a MovingAI map given as a scenario).
// Every input must end in a loaded scenario or a core::InputError; any other exception, a crash,
// a sanitizer report, a leak or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/layout.h"
#include "core/scenario.h"
#include "discretizer/cspace.h"
#include "discretizer/grid_map.h"

namespace {

// Resolves the starts of a loaded scenario when its raster is small enough to be quick (a metric
// field's raster takes a distance to every edge per cell: up to 4096^2 cells is valid but slow).
void exercise(const fieldcov::core::Scenario& s) {
  const fieldcov::discretizer::GridFrame frame = fieldcov::discretizer::grid_frame(s.field);
  if (static_cast<long>(frame.cols) * frame.rows <= 4096) {
    if (s.field.has_map() || s.field.boundary.size() + s.field.obstacles.size() < 64) {
      const auto starts = fieldcov::discretizer::start_cells(s, s.robots.count);
      FIELDCOV_ASSERT(static_cast<int>(starts.size()) == s.robots.count);
    }
  }
  // A generated layout is drawn again with another seed on small fields only: the generator's
  // connectivity searches may spend up to 2^20 + 64 visits per cell of the field (at most 2^26)
  // per layout (core/layout.cpp), a second under the fuzzer's instrumentation on a crowded field.
  if (s.field.has_random_layout() && static_cast<long>(frame.cols) * frame.rows <= 4096) {
    const auto other = fieldcov::core::with_layout_seed(s, s.layout_seed + 1);
    FIELDCOV_ASSERT(other.field.cells.size() == s.field.cells.size());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    exercise(fieldcov::core::load_scenario_string(text, "fuzz.toml"));
  } catch (const fieldcov::core::InputError&) {
  }
  return 0;
}
