// libFuzzer entry: the input is a MovingAI .map file (core::parse_movingai). Every input must end
// in a map of rows x cols cells or a core::InputError; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/movingai.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // The scenario loader's sniffing of the same text must not crash either.
  static_cast<void>(fieldcov::core::looks_like_movingai(text));
  try {
    const auto map = fieldcov::core::parse_movingai(text, "fuzz.map");
    FIELDCOV_ASSERT(map.cols >= 1 && map.rows >= 1);
    FIELDCOV_ASSERT(map.cells.size() == static_cast<std::size_t>(map.cols) * map.rows);
  } catch (const fieldcov::core::InputError& e) {
    // Every .map error points into the file.
    FIELDCOV_ASSERT(e.where().file == "fuzz.map");
  }
  return 0;
}
