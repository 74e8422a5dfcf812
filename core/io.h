#pragma once
// File output that never leaves a truncated result that looks valid.
#include <string>

namespace fieldcov::core {

/// Writes `bytes` to `path` via a temporary file in the same folder and a rename.
/// Creates missing parent folders. Throws std::runtime_error on failure.
void write_file_atomic(const std::string& path, const std::string& bytes);

/// Reads a whole file; throws InputError (naming the file) when it cannot be read.
std::string read_file(const std::string& path, const std::string& what);

}  // namespace fieldcov::core
