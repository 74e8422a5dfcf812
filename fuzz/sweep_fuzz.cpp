// libFuzzer entry: the input is a sweep file (study::parse_sweep_string), read as if it sat in
// study/examples/ so that its `scenario` paths resolve as the examples' do. Every input must end
// in a checked sweep or a core::InputError; anything else is a finding. A sweep that parses is
// expanded into its configurations when they are few.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "study/sweep_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fieldcov;
  static const std::string path = std::string(FIELDCOV_SOURCE_DIR) + "/study/examples/fuzz.toml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const study::SweepSpec spec = study::parse_sweep_string(text, path);
    FIELDCOV_ASSERT(!spec.seeds.empty());
    std::size_t count = 1;
    for (const study::VariedKey& vk : spec.vary) {
      FIELDCOV_ASSERT(!vk.values.empty());
      count *= vk.values.size();
    }
    FIELDCOV_ASSERT(static_cast<std::int64_t>(count * spec.seeds.size()) <= study::kMaxTrials);
    if (count <= 1000) {
      const auto configs = study::configurations(spec);
      FIELDCOV_ASSERT(configs.size() == count);
    }
  } catch (const core::InputError&) {
  }
  return 0;
}
