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
};

/// Reads DIR/run.json; nullopt when there is none. Throws InputError when it is not one.
std::optional<RunManifest> read_run_manifest(const std::string& dir);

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
  int m_lock_fd = -1;
  bool m_finished = false;
  bool m_wrote_running = false;
  std::optional<RunManifest> m_resumed;
  std::mutex m_mutex;
  std::vector<std::string> m_names;  ///< files written or kept, in order of first write
};

}  // namespace fieldcov::core
