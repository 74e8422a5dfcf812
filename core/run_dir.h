#pragma once
// A run directory as a transaction: every command that writes a run folder (train, eval --out,
// paper, sweep) opens one RunDir on it first and finishes it last.
//
//   open    takes an advisory lock (flock on DIR/.fieldcov.lock, never removed; a second writer
//           is refused at once, naming the holder's pid and command line), removes temporary
//           files of earlier writers (the lock shows they are dead), and checks what the folder
//           holds: a folder with another run (a run.json, or fieldcov's files without one) is
//           refused unless OpenMode::overwrite (its files are removed then: the files its
//           run.json lists and the names fieldcov writes, never other files) or, for
//           OpenMode::resume, an interrupted run of the same command (kept);
//   write   core::write_file_atomic under the folder; every file written there while the RunDir
//           is open is recorded, whoever writes it (figures, trial files);
//   finish  writes DIR/run.json last: command line, version, start and end time (UTC), status
//           and the size and digest (core::digest_hex) of every file of the run.
//
// run.json is also written (status "running", no files) when the first file of the run lands,
// so a folder of a killed run is recognised as one; with the lock free, "running" means the
// writer died (OpenMode::resume accepts it as interrupted). A RunDir destroyed without finish()
// (an exception) writes status "interrupted" if it wrote files, and leaves the folder as it
// found it (its earlier run.json back) if it wrote none.
//
// Shards (OpenMode::shard, `sweep --shard K/N`): several processes write one folder at once,
// each its own files. A shard takes the folder's lock shared (so shards run side by side, and a
// plain writer, which takes it exclusive, is refused while any shard runs and the other way
// round) and the lock of its own name exclusive (DIR/shards/<name>.lock: a second process of
// the same shard is refused). It never removes files (temporaries included: another shard may be
// writing them), accepts a folder holding a sweep's run or shards, and writes its manifest to
// DIR/shards/<name>.json instead of run.json, listing the files it wrote. A plain writer that
// finds shard manifests and no run.json takes them as an interrupted run of their command.
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace fieldcov::core {

/// The command line of this process (main() records it; run.json and the lock file show it).
struct CommandLine {
  std::string command;            ///< the subcommand: "train", "eval", "sweep", "paper", ...
  std::vector<std::string> args;  ///< every argument, argv[0] first
  std::string text() const;       ///< the arguments joined by blanks
};
/// Records argv (main() calls it once, before any RunDir opens).
void set_process_command_line(int argc, const char* const* argv);
/// What set_process_command_line recorded ("fieldcov <command>" when it was not called).
CommandLine process_command_line(const std::string& command_if_unset = "");

/// How a RunDir treats a folder that holds an earlier run.
struct OpenMode {
  bool overwrite = false;  ///< remove the earlier run's files first (--overwrite)
  /// Keep an interrupted (or killed: "running" with the lock free) run of the same command:
  /// train --resume, and every sweep (a rerun into its folder resumes).
  bool resume = false;
  bool resume_complete = false;  ///< with resume: accept a complete run of the same command too
  /// Non-empty: open as this shard (e.g. "2-of-4"; letters, digits, '-' only), see above.
  /// Implies resume; refused with overwrite.
  std::string shard = {};
};

/// run.json's status.
enum class RunStatus { Complete, Interrupted };

/// One file of a run as run.json lists it.
struct RunFile {
  std::uint64_t bytes = 0;
  std::string digest;  ///< core::digest_hex of the file
};

/// What a run.json says (read back: tests, resume).
struct RunManifest {
  std::string command;
  std::vector<std::string> args;
  std::string version, started, ended;
  std::string status;                    ///< "running", "interrupted" or "complete"
  std::map<std::string, RunFile> files;  ///< by name relative to the folder ('/'-separated)
  std::map<std::string, std::string> info;  ///< what the writer added (RunDir::set_info)
};

/// Reads DIR/run.json; nullopt when there is none. Throws InputError when it is not one.
std::optional<RunManifest> read_run_manifest(const std::string& dir);

/// Reads DIR/shards/<name>.json of every shard that wrote one, by shard name. Throws
/// InputError when one is not a manifest.
std::map<std::string, RunManifest> read_shard_manifests(const std::string& dir);

/// The shards running into `dir` now (their lock is held), by name, with their holder's text
/// ("pid N: command line").
std::map<std::string, std::string> running_shards(const std::string& dir);

/// The holder's text ("pid N: command line") when a plain writer (not a shard) holds `dir`'s
/// lock now; nullopt when none does.
std::optional<std::string> folder_writer(const std::string& dir);

/// The file names of the run folder `dir` (relative, '/'-separated, sorted) that fieldcov writes
/// (episodes.csv, qtable.bin, trials/<hash>.json, figures, ...), run.json and the lock aside.
std::vector<std::string> fieldcov_files_in(const std::string& dir);

class RunDir {
 public:
  /// Opens `dir` (created when missing) for a run of `command_line`; see the top of this file.
  /// Throws InputError (exit 2) when another process holds the folder or it holds another run.
  RunDir(std::string dir, CommandLine command_line, OpenMode mode);
  /// The same, as a pointer (a RunDir stays at one address: write_file_atomic finds it there).
  static std::unique_ptr<RunDir> open(const std::string& dir, const CommandLine& command_line,
                                      OpenMode mode);
  ~RunDir();
  RunDir(const RunDir&) = delete;
  RunDir& operator=(const RunDir&) = delete;

  const std::string& dir() const { return m_dir; }
  /// DIR/name.
  std::string path(const std::string& name) const;
  /// Writes DIR/name atomically (core::write_file_atomic) and records it.
  void write(const std::string& name, const std::string& bytes);
  /// The earlier run's manifest when OpenMode::resume kept it.
  const std::optional<RunManifest>& resumed() const { return m_resumed; }
  /// Adds `key`: `value` to the manifest's "info" (e.g. the sweep file a sweep ran).
  void set_info(const std::string& key, const std::string& value);
  /// The manifest's name in the folder: "run.json", or "shards/<name>.json" for a shard.
  const std::string& manifest_name() const { return m_manifest; }
  /// Writes run.json with `status` and every file of the run; the lock is released with the
  /// RunDir. Throws std::runtime_error when run.json cannot be written.
  void finish(RunStatus status);

  /// Called by write_file_atomic for every file written (internal).
  static void note_written(const std::string& path);

 private:
  void check_and_clear(OpenMode mode);
  void write_manifest(const std::string& status);
  void record(const std::string& name);

  std::string m_dir;
  std::string m_dir_abs;  ///< absolute, normal form: the prefix note_written matches
  CommandLine m_command;
  std::string m_started;
  std::string m_shard;
  std::string m_manifest = "run.json";
  std::map<std::string, std::string> m_info;
  int m_lock_fd = -1;
  int m_shard_lock_fd = -1;
  bool m_finished = false;
  bool m_wrote_running = false;
  std::optional<RunManifest> m_resumed;
  std::mutex m_mutex;
  std::vector<std::string> m_names;  ///< files written or kept, in order of first write
};

}  // namespace fieldcov::core
