#include "core/io.h"

#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "core/error.h"
#include "core/rng.h"

namespace fieldcov::core {

namespace {

std::mutex g_hook_mutex;
std::function<void(const std::string&)> g_written_hook;

constexpr const char* kTmpMark = ".fieldcov-";

InputError unreadable(const std::string& path, const std::string& what, const std::string& why) {
  return InputError::message({path, 0, 0}, "", "cannot read the " + what + ": " + why);
}

}  // namespace

bool is_atomic_temporary(const std::string& name) {
  if (name.size() < 2 || name[0] != '.' || !name.ends_with(".tmp")) return false;
  const std::size_t mark = name.rfind(kTmpMark);
  if (mark == std::string::npos || mark == 0) return false;
  // .<name>.fieldcov-<pid>-<n>.tmp
  const std::string tail = name.substr(mark + std::strlen(kTmpMark),
                                       name.size() - 4 - mark - std::strlen(kTmpMark));
  const std::size_t dash = tail.find('-');
  if (dash == std::string::npos || dash == 0 || dash + 1 == tail.size()) return false;
  for (std::size_t i = 0; i < tail.size(); ++i)
    if (i != dash && (tail[i] < '0' || tail[i] > '9')) return false;
  return true;
}

void set_written_hook(std::function<void(const std::string& path)> hook) {
  const std::lock_guard lock(g_hook_mutex);
  g_written_hook = std::move(hook);
}

std::string temporary_path_for(const std::string& path) {
  namespace fs = std::filesystem;
  static std::atomic<std::uint64_t> counter{0};
  const fs::path target(path);
  std::string tmp_name(1, '.');
  tmp_name.append(target.filename().string());
  tmp_name.append(kTmpMark);
  tmp_name.append(std::to_string(::getpid()));
  tmp_name.push_back('-');
  tmp_name.append(std::to_string(counter.fetch_add(1)));
  tmp_name.append(".tmp");
  return (target.parent_path() / tmp_name).string();
}

void file_written(const std::string& path) {
  std::function<void(const std::string&)> hook;
  {
    const std::lock_guard lock(g_hook_mutex);
    hook = g_written_hook;
  }
  if (hook) hook(path);  // outside the lock: the hook may write files itself
}

void write_file_atomic_stream(const std::string& path,
                              const std::function<void(const ByteSink& sink)>& produce) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (ec)
      throw std::runtime_error("cannot create folder " + target.parent_path().string() + ": " +
                               ec.message());
  }
  const fs::path tmp = temporary_path_for(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    const auto cannot_write = [&tmp] { return std::runtime_error("cannot write " + tmp.string()); };
    const ByteSink sink = [&out, &cannot_write](const char* data, std::size_t n) {
      out.write(data, static_cast<std::streamsize>(n));
      if (!out) throw cannot_write();
    };
    try {
      produce(sink);
      out.flush();
      if (!out) throw cannot_write();
      out.close();  // the last of the stream's buffer is written here: checked too
      if (out.fail()) throw cannot_write();
    } catch (...) {
      out.close();
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw;
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path + ": " + ec.message());
  }
  file_written(path);
}

void write_file_atomic(const std::string& path, const std::string& bytes) {
  write_file_atomic_stream(path,
                           [&bytes](const ByteSink& sink) { sink(bytes.data(), bytes.size()); });
}

std::uint64_t input_file_size(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    throw unreadable(path, what, errno == ENOENT ? "no such file" : std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) throw unreadable(path, what, "it is a directory");
  if (!S_ISREG(st.st_mode)) {
    throw unreadable(path, what, "it is not a regular file (a FIFO, a device or a socket)");
  }
  return static_cast<std::uint64_t>(st.st_size);
}

std::string byte_count_text(std::uint64_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

namespace {

// Up to `limit` bytes of the file; `limit + 1` read means "more than limit".
std::string read_up_to(const std::string& path, std::uint64_t limit, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw unreadable(path, what, std::strerror(errno));
  std::string text;
  std::array<char, 1 << 16> buffer{};
  while (in && text.size() <= limit) {
    const std::uint64_t want = std::min<std::uint64_t>(buffer.size(), limit + 1 - text.size());
    in.read(buffer.data(), static_cast<std::streamsize>(want));
    text.append(buffer.data(), static_cast<std::size_t>(in.gcount()));
  }
  return text;
}

}  // namespace

std::string read_file_bounded(const std::string& path, std::uint64_t max_bytes,
                              const std::string& what) {
  const std::uint64_t size = input_file_size(path, what);
  const std::string too_large = "larger than " + byte_count_text(max_bytes);
  if (size > max_bytes) throw unreadable(path, what, too_large);
  std::string text = read_up_to(path, max_bytes, what);
  if (text.size() > max_bytes) throw unreadable(path, what, too_large);
  return text;
}

std::string read_file_head(const std::string& path, std::uint64_t bytes, const std::string& what) {
  input_file_size(path, what);
  std::string text = read_up_to(path, bytes, what);
  if (text.size() > bytes) text.resize(static_cast<std::size_t>(bytes));
  return text;
}

namespace {

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull;

// FNV-1a 64 of `n` more bytes, from the state `h`.
std::uint64_t fnv1a(std::uint64_t h, const char* data, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string hex16(std::uint64_t h) {
  char buffer[17];
  std::snprintf(buffer, sizeof(buffer), "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

InputError cannot_open(const std::string& path, const std::string& what) {
  return InputError::message({path, 0, 0}, "", "cannot open " + what + " file");
}

}  // namespace

std::uint64_t digest64(const std::string& bytes) {
  return mix64(fnv1a(kFnvOffset, bytes.data(), bytes.size()));
}

std::string digest_hex(const std::string& bytes) { return hex16(digest64(bytes)); }

void Digest64::add(const char* data, std::size_t n) { m_h = fnv1a(m_h, data, n); }

std::uint64_t Digest64::value() const { return mix64(m_h); }

std::string read_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw cannot_open(path, what);
  std::string text;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec) {
    text.resize(static_cast<std::size_t>(size));
    in.read(text.data(), static_cast<std::streamsize>(size));
    text.resize(static_cast<std::size_t>(in.gcount()));
  }
  // What is left (a file that grew, or one whose size is not known: /proc files say 0).
  std::array<char, 1 << 16> buffer{};
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    text.append(buffer.data(), static_cast<std::size_t>(in.gcount()));
  }
  return text;
}

FileDigest digest_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw cannot_open(path, what);
  std::vector<char> buffer(std::size_t{1} << 20);
  std::uint64_t h = kFnvOffset;
  FileDigest out;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    h = fnv1a(h, buffer.data(), got);
    out.bytes += got;
  }
  out.hex = hex16(mix64(h));
  return out;
}

}  // namespace fieldcov::core
