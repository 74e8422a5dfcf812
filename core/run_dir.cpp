#include "core/run_dir.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/io.h"
#include "core/version.h"

namespace fieldcov::core {

namespace {

namespace fs = std::filesystem;

constexpr const char* kManifest = "run.json";
constexpr const char* kLock = ".fieldcov.lock";
constexpr int kManifestFormat = 1;

std::mutex g_command_mutex;
std::optional<CommandLine> g_command_line;

// The open RunDirs, for write_file_atomic's hook. Recursive: writing run.json from inside the
// hook comes back through it on the same thread.
std::recursive_mutex g_registry_mutex;
std::vector<RunDir*> g_registry;

// The files fieldcov writes into a run folder (top level unless the pattern has a folder).
struct NamePattern {
  const char* prefix;
  const char* suffix;  ///< nullptr: `prefix` is the whole name
};
constexpr NamePattern kFieldcovNames[] = {
    // train and eval
    {"episodes.csv", nullptr},
    {"summary.json", nullptr},
    {"summary.md", nullptr},
    {"qtable.bin", nullptr},
    {"learning-curve.png", nullptr},
    {"learning-curve.svg", nullptr},
    {"coverage.png", nullptr},
    {"checkpoint", ""},  // train's checkpoints (any name starting so)
    // paper
    {"runs.csv", nullptr},
    {"tables.md", nullptr},
    {"fig3-robots.png", nullptr},
    {"fig3-robots.svg", nullptr},
    {"fig5-delta.png", nullptr},
    {"fig5-delta.svg", nullptr},
    {"fig4-coverage-N", ".png"},
    {"fig6-coverage-d", ".png"},
    // sweep
    {"results.csv", nullptr},
    {"timings.csv", nullptr},
    {"table.md", nullptr},
    {"trials/", ".json"},
    {"trials/", ".failed"},  // a trial that threw: its error (a rerun computes it again)
    {"shards/", ".json"},    // the manifests of `sweep --shard` runs
};

// A sweep's kept artifacts of one trial ([output] keep): trials/<16 hex digits>/<file>.
constexpr const char* kTrialArtifacts[] = {"qtable.bin", "episodes.csv", "learning-curve.svg",
                                           "learning-curve.png"};

bool is_trial_artifact(const std::string& name) {
  if (!name.starts_with("trials/")) return false;
  const std::string rest = name.substr(7);
  const std::size_t slash = rest.find('/');
  if (slash != 16 || rest.find('/', slash + 1) != std::string::npos) return false;
  if (!std::all_of(rest.begin(), rest.begin() + 16, [](char c) {
        return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
      })) {
    return false;
  }
  const std::string file = rest.substr(slash + 1);
  return std::any_of(std::begin(kTrialArtifacts), std::end(kTrialArtifacts),
                     [&](const char* a) { return file == a; });
}

bool is_fieldcov_name(const std::string& name) {
  if (is_trial_artifact(name)) return true;
  return std::any_of(std::begin(kFieldcovNames), std::end(kFieldcovNames),
                     [&](const NamePattern& p) {
                       if (p.suffix == nullptr) return name == p.prefix;
                       const std::string rest = name.substr(std::min(name.size(),
                                                                     std::strlen(p.prefix)));
                       return name.starts_with(p.prefix) && rest.ends_with(p.suffix) &&
                              rest.find('/') == std::string::npos &&
                              rest.size() > std::strlen(p.suffix);
                     });
}

// A temporary file of a writer: write_file_atomic's, or the "<fieldcov name>.tmp" that
// earlier fieldcov versions used for every writer.
bool is_temporary(const std::string& relative) {
  const std::string file = fs::path(relative).filename().string();
  if (is_atomic_temporary(file)) return true;
  return relative.ends_with(".tmp") && is_fieldcov_name(relative.substr(0, relative.size() - 4));
}

std::string relative_name(const fs::path& p, const fs::path& dir) {
  return p.lexically_relative(dir).generic_string();
}

// Whether a folder scan looks at this entry: the top level and one folder down, and under
// trials/ one more (a trial's kept artifacts). Deeper entries are skipped, and not descended into.
bool scanned(fs::recursive_directory_iterator& it, const fs::path& dir) {
  const int depth = it.depth();
  if (depth <= 1) return true;
  if (depth == 2 && relative_name(it->path(), dir).starts_with("trials/")) {
    it.disable_recursion_pending();
    return true;
  }
  it.disable_recursion_pending();
  return false;
}

bool valid_shard_name(const std::string& name) {
  return !name.empty() && name.size() <= 64 &&
         std::all_of(name.begin(), name.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                  c == '-';
         });
}

// Whether another process holds the flock of `path` (a file that exists).
std::optional<std::string> held_by(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<std::string> holder;
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0) {
    char buffer[1024];
    const ssize_t n = ::pread(fd, buffer, sizeof(buffer) - 1, 0);
    std::string text = n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : "";
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    holder = text.empty() ? "a process that did not say which" : text;
  }
  ::close(fd);
  return holder;
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

std::string absolute_normal(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  if (ec) p = path;
  std::string s = p.lexically_normal().generic_string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

// What the lock file says about its holder, waiting briefly for a writer that has just taken
// the lock to fill it in.
std::string holder_of(int fd) {
  for (int attempt = 0; attempt < 50; ++attempt) {
    char buffer[1024];
    const ssize_t n = ::pread(fd, buffer, sizeof(buffer) - 1, 0);
    if (n > 0) {
      std::string text(buffer, static_cast<std::size_t>(n));
      while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
      std::replace(text.begin(), text.end(), '\n', ' ');
      return text;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "a process that did not say which";
}

}  // namespace

std::string CommandLine::text() const {
  std::string out;
  for (const std::string& a : args) out += (out.empty() ? "" : " ") + a;
  return out;
}

void set_process_command_line(int argc, const char* const* argv) {
  CommandLine c;
  for (int i = 0; i < argc; ++i) c.args.emplace_back(argv[i]);
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') {
      c.command = argv[i];
      break;
    }
  }
  const std::lock_guard lock(g_command_mutex);
  g_command_line = std::move(c);
}

CommandLine process_command_line(const std::string& command_if_unset) {
  const std::lock_guard lock(g_command_mutex);
  if (g_command_line) return *g_command_line;
  return CommandLine{command_if_unset, {"fieldcov", command_if_unset}};
}

namespace {

std::optional<RunManifest> read_manifest_file(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  const std::string text = read_file_bounded(path, 64u << 20, "run manifest");
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    RunManifest m;
    m.command = j.at("command").get<std::string>();
    m.args = j.at("args").get<std::vector<std::string>>();
    m.version = j.at("fieldcov").get<std::string>();
    m.started = j.at("started").get<std::string>();
    m.ended = j.at("ended").is_null() ? "" : j.at("ended").get<std::string>();
    m.status = j.at("status").get<std::string>();
    for (const auto& [name, f] : j.at("files").items()) {
      m.files[name] = RunFile{f.at("bytes").get<std::uint64_t>(), f.at("digest").get<std::string>()};
    }
    if (j.contains("info")) {
      for (const auto& [key, value] : j.at("info").items()) m.info[key] = value.get<std::string>();
    }
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw InputError::message({path, 0, 0}, "",
                              std::string("not a fieldcov run manifest (") + e.what() + ")");
  }
}

}  // namespace

std::optional<RunManifest> read_run_manifest(const std::string& dir) {
  return read_manifest_file((fs::path(dir) / kManifest).string());
}

std::map<std::string, RunManifest> read_shard_manifests(const std::string& dir) {
  std::map<std::string, RunManifest> out;
  std::error_code ec;
  const fs::path shards = fs::path(dir) / "shards";
  if (!fs::is_directory(shards, ec)) return out;
  for (const auto& entry : fs::directory_iterator(shards, ec)) {
    const fs::path& p = entry.path();
    if (p.extension() != ".json" || !entry.is_regular_file(ec)) continue;
    if (is_atomic_temporary(p.filename().string())) continue;
    if (std::optional<RunManifest> m = read_manifest_file(p.string())) {
      out[p.stem().string()] = std::move(*m);
    }
  }
  return out;
}

std::map<std::string, std::string> running_shards(const std::string& dir) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  const fs::path shards = fs::path(dir) / "shards";
  if (!fs::is_directory(shards, ec)) return out;
  for (const auto& entry : fs::directory_iterator(shards, ec)) {
    const fs::path& p = entry.path();
    if (p.extension() != ".lock") continue;
    if (std::optional<std::string> holder = held_by(p)) out[p.stem().string()] = *holder;
  }
  return out;
}

std::optional<std::string> folder_writer(const std::string& dir) {
  const fs::path lock = fs::path(dir) / kLock;
  std::error_code ec;
  if (!fs::exists(lock, ec)) return std::nullopt;
  // Shards hold it shared: a shared lock is then granted, and only a plain writer refuses it.
  return held_by(lock);
}

std::vector<std::string> fieldcov_files_in(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!scanned(it, dir)) continue;
    if (!it->is_regular_file(ec)) continue;
    const std::string name = relative_name(it->path(), dir);
    if (is_fieldcov_name(name)) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

RunDir::RunDir(std::string dir, CommandLine command_line, OpenMode mode)
    : m_dir(std::move(dir)),
      m_command(std::move(command_line)),
      m_started(utc_now()),
      m_shard(mode.shard) {
  if (m_dir.empty()) m_dir = ".";
  if (!m_shard.empty()) {
    FIELDCOV_ASSERT(valid_shard_name(m_shard));
    if (mode.overwrite) {
      throw InputError::message({"--overwrite", 0, 0}, "overwrite",
                                "a shard cannot replace the folder's run (the other shards' "
                                "files are in it); remove the folder first, or run without --shard");
    }
    m_manifest = "shards/" + m_shard + ".json";
  }
  std::error_code ec;
  if (fs::exists(m_dir, ec) && !fs::is_directory(m_dir, ec)) {
    throw InputError::message({m_dir, 0, 0}, "", "the run folder is not a directory");
  }
  fs::create_directories(m_dir, ec);
  if (ec) {
    throw InputError::message({m_dir, 0, 0}, "", "cannot create the run folder: " + ec.message());
  }
  const std::string lock_path = (fs::path(m_dir) / kLock).string();
  m_lock_fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (m_lock_fd < 0) {
    throw InputError::message({m_dir, 0, 0}, "",
                              std::string("cannot open the run folder's lock file: ") +
                                  std::strerror(errno));
  }
  if (::flock(m_lock_fd, (m_shard.empty() ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
    const int error = errno;
    std::string holder;
    if (error == EWOULDBLOCK) {
      // Shards hold the folder's lock shared and do not write their names into its file.
      const std::map<std::string, std::string> shards = running_shards(m_dir);
      if (!shards.empty() && m_shard.empty()) {
        holder = "shard";
        if (shards.size() > 1) holder += "s";
        for (const auto& [name, text] : shards) holder += " " + name + " (" + text + ")";
      } else {
        holder = holder_of(m_lock_fd);
      }
    }
    ::close(m_lock_fd);
    m_lock_fd = -1;
    if (error != EWOULDBLOCK) {
      throw InputError::message({m_dir, 0, 0}, "",
                                std::string("cannot lock the run folder: ") + std::strerror(error));
    }
    throw InputError::message({m_dir, 0, 0}, "",
                              "another fieldcov run is writing into this folder (" + holder +
                                  "); wait for it to end or give another --out");
  }
  const std::string holder =
      "pid " + std::to_string(::getpid()) + ": " + m_command.text() + "\n";
  auto put = [](int fd, const std::string& text) {
    // A failure only makes a refused writer's message poorer; the lock holds.
    if (::ftruncate(fd, 0) == 0) {
      [[maybe_unused]] const ssize_t n = ::pwrite(fd, text.data(), text.size(), 0);
    }
  };
  std::string previous;
  if (m_shard.empty()) {
    // The lock file names its holder (a refused open puts the earlier text back).
    previous = read_file(lock_path, "lock");
    put(m_lock_fd, holder);
  } else {
    // The shard's own lock: one process per shard name.
    fs::create_directories(fs::path(m_dir) / "shards", ec);
    const std::string shard_lock = (fs::path(m_dir) / "shards" / (m_shard + ".lock")).string();
    m_shard_lock_fd = ::open(shard_lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (m_shard_lock_fd < 0 || ::flock(m_shard_lock_fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string other =
          m_shard_lock_fd >= 0 && error == EWOULDBLOCK ? holder_of(m_shard_lock_fd) : "";
      if (m_shard_lock_fd >= 0) ::close(m_shard_lock_fd);
      ::close(m_lock_fd);
      m_shard_lock_fd = m_lock_fd = -1;
      if (other.empty()) {
        throw InputError::message({m_dir, 0, 0}, "",
                                  "cannot lock shard " + m_shard + ": " + std::strerror(error));
      }
      throw InputError::message({m_dir, 0, 0}, "",
                                "shard " + m_shard + " is already running into this folder (" +
                                    other + "); each shard runs once at a time");
    }
    put(m_shard_lock_fd, holder);
  }
  try {
    check_and_clear(mode);
  } catch (...) {
    if (m_shard.empty()) put(m_lock_fd, previous);
    if (m_shard_lock_fd >= 0) ::close(m_shard_lock_fd);
    ::close(m_lock_fd);
    throw;
  }
  m_dir_abs = absolute_normal(m_dir);
  set_written_hook(&RunDir::note_written);
  const std::lock_guard lock(g_registry_mutex);
  g_registry.push_back(this);
}

std::unique_ptr<RunDir> RunDir::open(const std::string& dir, const CommandLine& command_line,
                                     OpenMode mode) {
  return std::make_unique<RunDir>(dir, command_line, mode);
}

void RunDir::check_and_clear(OpenMode mode) {
  std::error_code ec;
  // Temporary files of earlier writers: we hold the lock, so their writers are gone.
  std::vector<fs::path> stale;
  for (auto it = fs::recursive_directory_iterator(m_dir, ec);
       m_shard.empty() && !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!scanned(it, m_dir)) continue;
    if (it->is_regular_file(ec) && is_temporary(relative_name(it->path(), m_dir))) {
      stale.push_back(it->path());
    }
  }
  for (const fs::path& p : stale) fs::remove(p, ec);

  const std::string manifest_path = (fs::path(m_dir) / kManifest).string();
  std::optional<RunManifest> old;
  try {
    old = read_run_manifest(m_dir);
  } catch (const InputError&) {
    if (!mode.overwrite) throw;
    old = RunManifest{};  // an unreadable run.json: replaced with the rest
    old->status = "unreadable";
  }
  std::map<std::string, RunManifest> shards;
  try {
    shards = read_shard_manifests(m_dir);
  } catch (const InputError&) {
    if (!mode.overwrite) throw;
  }
  const std::vector<std::string> ours = fieldcov_files_in(m_dir);
  if (!old && ours.empty()) return;  // a fresh folder (or only files that are not fieldcov's)

  if (!m_shard.empty()) {
    // A shard: the folder must hold runs of this command only (a sweep's run.json, other
    // shards); its own earlier manifest, if any, is what it resumes.
    const RunManifest* other = old ? &*old : nullptr;
    for (const auto& [name, m] : shards) {
      if (other == nullptr || m.command != m_command.command) other = &m;
    }
    if (other == nullptr) {
      std::string listed;
      for (std::size_t i = 0; i < ours.size() && i < 3; ++i) listed += (i ? ", " : "") + ours[i];
      if (ours.size() > 3) listed += ", ...";
      throw InputError::message({m_dir, 0, 0}, "",
                                "the folder holds files of another fieldcov run (" + listed +
                                    ") and no run.json; give another --out");
    }
    if (other->command != m_command.command) {
      throw InputError::message({m_dir, 0, 0}, "",
                                "the folder holds a `" + other->command + "` run (started " +
                                    other->started + "), not a `" + m_command.command +
                                    "` run to add a shard to; give another --out");
    }
    const auto own = shards.find(m_shard);
    if (own != shards.end()) {
      m_resumed = own->second;
      for (const auto& [name, file] : own->second.files) {
        if (fs::is_regular_file(fs::path(m_dir) / name, ec)) m_names.push_back(name);
      }
    }
    return;
  }
  if (!old && !shards.empty() && !mode.overwrite) {
    // Only shards ran here: their command's run, interrupted (a plain writer completes it).
    old = shards.begin()->second;
    for (const auto& [name, m] : shards) {
      if (m.command != old->command) old = m;
    }
    old->status = "interrupted";
  }

  if (mode.overwrite) {
    std::vector<std::string> remove = ours;
    if (old) {
      for (const auto& [name, file] : old->files) remove.push_back(name);
    }
    for (const std::string& name : remove) {
      const fs::path p = fs::path(m_dir) / name;
      if (fs::is_regular_file(p, ec)) fs::remove(p, ec);
    }
    fs::remove(manifest_path, ec);
    const fs::path trials = fs::path(m_dir) / "trials";
    if (fs::is_directory(trials, ec)) {
      for (const auto& entry : fs::directory_iterator(trials, ec)) {
        if (entry.is_directory(ec) && fs::is_empty(entry.path(), ec)) fs::remove(entry.path(), ec);
      }
      if (fs::is_empty(trials, ec)) fs::remove(trials, ec);
    }
    return;
  }
  const std::string hint = "; give --overwrite to replace it (its files are removed first) or "
                           "another --out";
  if (!old) {
    std::string listed;
    for (std::size_t i = 0; i < ours.size() && i < 3; ++i) listed += (i ? ", " : "") + ours[i];
    if (ours.size() > 3) listed += ", ...";
    throw InputError::message({m_dir, 0, 0}, "",
                              "the folder holds files of another fieldcov run (" + listed +
                                  ") and no run.json" + hint);
  }
  const bool same = old->command == m_command.command;
  // "running" with the lock free: the writer died, so the run is interrupted.
  const bool interrupted = old->status == "interrupted" || old->status == "running";
  if (mode.resume && same && (interrupted || (mode.resume_complete && old->status == "complete"))) {
    m_resumed = old;
    m_names = ours;
    for (const auto& [name, file] : old->files) {
      if (std::find(m_names.begin(), m_names.end(), name) == m_names.end() &&
          fs::is_regular_file(fs::path(m_dir) / name, ec)) {
        m_names.push_back(name);
      }
    }
    return;
  }
  const std::string state = old->status == "running"       ? "an unfinished (killed)"
                            : old->status == "interrupted" ? "an interrupted"
                                                           : "a " + old->status;
  std::string what = state + " `" + old->command + "` run (run.json, started " + old->started + ")";
  if (mode.resume && !same) {
    throw InputError::message({m_dir, 0, 0}, "",
                              "the folder holds " + what + ", not a `" + m_command.command +
                                  "` run to resume");
  }
  if (mode.resume && !interrupted) {
    throw InputError::message({m_dir, 0, 0}, "",
                              "the folder holds " + what + ": nothing to resume" + hint);
  }
  // train, eval and paper continue an interrupted run of theirs with --resume DIR.
  const bool resumable = interrupted && same &&
                         (old->command == "train" || old->command == "eval" ||
                          old->command == "paper");
  const std::string resume_hint =
      resumable ? "; continue it with the same command and --resume " + m_dir + "," : "";
  throw InputError::message({m_dir, 0, 0}, "", "the folder holds " + what + resume_hint +
                                                   (resumable ? hint.substr(1) : hint));
}

RunDir::~RunDir() {
  {
    const std::lock_guard lock(g_registry_mutex);
    g_registry.erase(std::remove(g_registry.begin(), g_registry.end(), this), g_registry.end());
  }
  if (!m_finished && m_wrote_running) {
    try {
      write_manifest("interrupted");
    } catch (...) {  // a destructor must not throw; run.json says "running" then
    }
  }
  if (m_shard_lock_fd >= 0) ::close(m_shard_lock_fd);
  if (m_lock_fd >= 0) ::close(m_lock_fd);
}

std::string RunDir::path(const std::string& name) const {
  return (fs::path(m_dir) / name).string();
}

void RunDir::write(const std::string& name, const std::string& bytes) {
  write_file_atomic(path(name), bytes);  // recorded through note_written
}

void RunDir::set_info(const std::string& key, const std::string& value) {
  const std::lock_guard lock(m_mutex);
  m_info[key] = value;
}

void RunDir::finish(RunStatus status) {
  write_manifest(status == RunStatus::Complete ? "complete" : "interrupted");
  m_finished = true;
}

void RunDir::note_written(const std::string& path) {
  const std::string abs = absolute_normal(path);
  const std::lock_guard lock(g_registry_mutex);
  for (RunDir* r : g_registry) {
    if (abs.size() > r->m_dir_abs.size() + 1 && abs.starts_with(r->m_dir_abs) &&
        abs[r->m_dir_abs.size()] == '/') {
      r->record(abs.substr(r->m_dir_abs.size() + 1));
    }
  }
}

void RunDir::record(const std::string& name) {
  // Manifests are never a run's files: its own is written last, and another shard's (a second
  // RunDir of the folder in this process: tests) belongs to that shard.
  if (name == kManifest || name == m_manifest) return;
  if (name.starts_with("shards/") && name.ends_with(".json")) return;
  const std::lock_guard lock(m_mutex);
  if (std::find(m_names.begin(), m_names.end(), name) == m_names.end()) m_names.push_back(name);
  if (!m_wrote_running) {
    m_wrote_running = true;
    write_manifest("running");
  }
}

void RunDir::write_manifest(const std::string& status) {
  nlohmann::ordered_json files = nlohmann::ordered_json::object();
  if (status != "running") {
    std::vector<std::string> names = m_names;
    std::sort(names.begin(), names.end());
    for (const std::string& name : names) {
      std::error_code ec;
      const fs::path p = fs::path(m_dir) / name;
      if (!fs::is_regular_file(p, ec)) continue;  // written, then removed by the run
      // Through a buffer: a run's largest file (a Q-table of millions of states) is not read
      // into memory again to be digested.
      const FileDigest d = digest_file(p.string(), "run");
      files[name] = {{"bytes", d.bytes}, {"digest", d.hex}};
    }
  }
  nlohmann::ordered_json j;
  j["format"] = kManifestFormat;
  j["fieldcov"] = kVersion;
  j["command"] = m_command.command;
  j["args"] = m_command.args;
  j["pid"] = static_cast<long long>(::getpid());
  j["started"] = m_started;
  j["ended"] = status == "running" ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(utc_now());
  j["status"] = status;
  if (m_resumed) j["resumed_from"] = m_resumed->started;
  if (!m_shard.empty()) j["shard"] = m_shard;
  if (!m_info.empty()) j["info"] = m_info;
  j["digest"] = "FNV-1a 64 then the splitmix64 finalizer, 16 hex digits (core::digest_hex)";
  j["files"] = std::move(files);
  write_file_atomic(path(m_manifest), j.dump(2) + "\n");
}

}  // namespace fieldcov::core
