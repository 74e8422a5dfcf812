// libFuzzer entry: the input is a qtable.bin (learner::load_qtable_bytes). Every input must end in
// a table or a core::InputError; anything else is a finding.
//
// A file whose CRC-32 trailer is wrong is refused before its entries are read, so a mutated file
// would almost never reach the entry checks. Each input is therefore loaded twice: as given, and
// with its last four bytes replaced by the CRC-32 of the rest (the trailer save_qtable writes).
// A table that loads is saved again and must reload to the same bytes.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include <zlib.h>

#include "core/error.h"
#include "learner/qtable.h"

namespace {

void load(const std::string& bytes) {
  using namespace fieldcov;
  try {
    learner::QTableInfo info;
    const learner::AnyQTable table = learner::load_qtable_bytes(bytes, "fuzz.bin", &info);
    FIELDCOV_ASSERT(learner::table_states(table) == info.entries);
    FIELDCOV_ASSERT(learner::table_actions(table) == info.actions);
    FIELDCOV_ASSERT(learner::table_delta(table) == info.delta);
    FIELDCOV_ASSERT(learner::serialize_qtable(table) == bytes);
  } catch (const core::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  load(bytes);
  if (size >= 4) {
    const std::uint32_t c = static_cast<std::uint32_t>(crc32(
        crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(data), static_cast<uInt>(size - 4)));
    std::memcpy(bytes.data() + size - 4, &c, 4);
    if (bytes.compare(0, std::string::npos, reinterpret_cast<const char*>(data), size) != 0) {
      load(bytes);
    }
  }
  return 0;
}
