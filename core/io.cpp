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
#include <sstream>
#include <stdexcept>
#include <system_error>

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

void write_file_atomic(const std::string& path, const std::string& bytes) {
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
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path + ": " + ec.message());
  }
  file_written(path);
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

std::uint64_t digest64(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return mix64(h);
}

std::string digest_hex(const std::string& bytes) {
  const std::uint64_t h = digest64(bytes);
  char buffer[17];
  std::snprintf(buffer, sizeof(buffer), "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

std::string read_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError::message({path, 0, 0}, "", "cannot open " + what + " file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace fieldcov::core
