#pragma once
// The scenario library's files, for tests that run something on every library scenario.
#include <algorithm>
#include <filesystem>
#include <vector>

namespace fieldcov::testing {

/// The `.toml` files of the source tree's `scenarios/` folder (not its subfolders), sorted.
inline std::vector<std::filesystem::path> library_scenarios() {
  namespace fs = std::filesystem;
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(FIELDCOV_SOURCE_DIR) / "scenarios")) {
    if (e.is_regular_file() && e.path().extension() == ".toml") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace fieldcov::testing
