#pragma once
// File output that never leaves a truncated result that looks valid, and input reading that
// never hangs on a folder, a FIFO or a device and never reads more than a bound.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace fieldcov::core {

/// Writes `bytes` to `path` via a temporary file of a name unique to this process and call
/// (`.<name>.fieldcov-<pid>-<n>.tmp`, in the same folder) and a rename, so two writers never
/// share a temporary file and a reader sees the old or the new file, never a part. Creates
/// missing parent folders. Throws std::runtime_error on failure (the temporary file is removed).
/// An open core::RunDir (core/run_dir.h) whose folder holds `path` records the file.
void write_file_atomic(const std::string& path, const std::string& bytes);

/// Where write_file_atomic_stream's producer puts the file's bytes: each call hands `n` bytes to
/// the file (no copy is kept beyond the stream's own few KiB) and throws std::runtime_error when
/// they cannot be written.
using ByteSink = std::function<void(const char* data, std::size_t n)>;

/// write_file_atomic for a file that is not built in memory first: `produce` writes the bytes
/// through the sink it is given, in pieces of any size (a producer of many small pieces buffers
/// them itself: each call costs a std::function call and a stream write). The same temporary
/// file, rename, parent folders, RunDir record and messages as write_file_atomic. When a write
/// fails or `produce` throws, the temporary file is removed, `path` is left as it was and the
/// exception propagates.
void write_file_atomic_stream(const std::string& path,
                              const std::function<void(const ByteSink& sink)>& produce);

/// A temporary name for writing `path` that no other writer uses (this process's id and a
/// counter): `.<name>.fieldcov-<pid>-<n>.tmp` in the same folder. For writers that cannot go
/// through write_file_atomic (ffmpeg writes the video itself); rename it to `path` when done
/// and call file_written(path).
std::string temporary_path_for(const std::string& path);

/// Tells an open core::RunDir that `path` was written (write_file_atomic does it itself).
void file_written(const std::string& path);

/// Whether `name` (a file name, no folder) is a temporary file of write_file_atomic.
bool is_atomic_temporary(const std::string& name);

/// Called by write_file_atomic after each rename with the path written (core/run_dir.cpp
/// installs it; nullptr: none). Not for other callers.
void set_written_hook(std::function<void(const std::string& path)> hook);

/// The size of the regular file `path`, checked before anything is opened: throws InputError
/// naming the file ("cannot read the <what>: no such file" / ": it is a directory" / ": it is
/// not a regular file (a FIFO, a device or a socket)") otherwise, so that a folder, a FIFO or
/// /dev/zero given as a file is refused at once instead of blocking or reading forever.
std::uint64_t input_file_size(const std::string& path, const std::string& what);

/// Reads the whole regular file `path` of at most `max_bytes` (checked against its size before
/// reading, and again while reading, should it grow). Throws InputError as input_file_size does,
/// and "larger than <max>" for a bigger file. `what` names the file's kind ("scenario", "policy").
std::string read_file_bounded(const std::string& path, std::uint64_t max_bytes,
                              const std::string& what);

/// The first `bytes` bytes of the regular file `path` (fewer when it is shorter).
std::string read_file_head(const std::string& path, std::uint64_t bytes, const std::string& what);

/// "16 MiB", "512 KiB", "100 bytes": a byte count for messages.
std::string byte_count_text(std::uint64_t bytes);

/// A 64-bit digest of `bytes` as 16 lowercase hex digits: FNV-1a 64 of the bytes, then the
/// splitmix64 finalizer (core::mix64). Not cryptographic: it finds changed or truncated files,
/// not deliberate forgeries. Used by run.json (core/run_dir.h) and the sweep's trial files.
std::string digest_hex(const std::string& bytes);
/// The same digest as a number.
std::uint64_t digest64(const std::string& bytes);
/// digest64 of bytes given in pieces: add() them in order, then value().
class Digest64 {
 public:
  void add(const char* data, std::size_t n);
  std::uint64_t value() const;

 private:
  std::uint64_t m_h = 0xcbf29ce484222325ull;  // FNV-1a's offset basis
};

/// Reads a whole file; throws InputError (naming the file) when it cannot be read. For files
/// fieldcov wrote itself; user input goes through read_file_bounded. The string is sized from
/// the file's size up front: the file's bytes are held once, not in a growing buffer and a copy.
std::string read_file(const std::string& path, const std::string& what);

/// The size and digest of a whole file.
struct FileDigest {
  std::uint64_t bytes = 0;
  std::string hex;  ///< digest_hex of the file's bytes
};
/// The size and digest_hex of the file `path`, read through a 1 MiB buffer instead of into
/// memory (the figures of read_file, then size and digest_hex). Throws as read_file does.
FileDigest digest_file(const std::string& path, const std::string& what);

}  // namespace fieldcov::core
