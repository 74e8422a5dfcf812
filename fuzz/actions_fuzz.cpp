// libFuzzer entry: the input is an actions CSV of `fieldcov replay --actions`
// (app::parse_action_csv). The first byte picks the team: its low four bits the robot count
// (0 for 16), bit 0x40 eight actions instead of four, so "2step,robot,action..." is two robots
// with four moves and "B..." two robots with eight. Every input must end in a script of one row of
// `robots` actions per step or a core::InputError; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/replay.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fieldcov;
  if (size == 0) return 0;
  const int robots = (data[0] & 0x0f) == 0 ? 16 : (data[0] & 0x0f);
  const int actions = (data[0] & 0x40) != 0 ? 8 : 4;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    const app::ActionScript script = app::parse_action_csv(text, "fuzz.csv", robots, actions);
    for (const auto& step : script) {
      FIELDCOV_ASSERT(static_cast<int>(step.size()) == robots);
      for (const env::Action a : step) FIELDCOV_ASSERT(static_cast<int>(a) < actions);
    }
  } catch (const core::InputError&) {
  }
  return 0;
}
