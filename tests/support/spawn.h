#pragma once
// The built `fieldcov` binary as a child process the test can signal or kill (fork and exec,
// no shell), for the interruption and resume tests; and the comparison of two train folders
// "timings aside".
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.h"

namespace fieldcov::testing {

/// A running `fieldcov ARGS` in `cwd`, stdout and stderr into `cwd`/stdout.txt, stderr.txt.
class Child {
 public:
  Child(const fs::path& cwd, const std::vector<std::string>& args) : m_cwd(cwd) {
    std::vector<std::string> argv = {kBinary};
    argv.insert(argv.end(), args.begin(), args.end());
    const std::string out = (cwd / "stdout.txt").string(), err = (cwd / "stderr.txt").string();
    m_pid = ::fork();
    if (m_pid == 0) {
      if (::chdir(cwd.c_str()) != 0) ::_exit(126);
      const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (o < 0 || e < 0) ::_exit(126);
      ::dup2(o, 1);
      ::dup2(e, 2);
      std::vector<char*> raw;
      for (std::string& a : argv) raw.push_back(a.data());
      raw.push_back(nullptr);
      ::execv(raw[0], raw.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (m_pid > 0 && !m_reaped) {
      ::kill(m_pid, SIGKILL);
      wait();
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  void signal(int sig) const { ::kill(m_pid, sig); }
  /// Waits for the end: the exit status, or -signal when a signal ended it.
  int wait() {
    if (m_reaped) return m_status;
    int raw = 0;
    ::waitpid(m_pid, &raw, 0);
    m_reaped = true;
    m_status = WIFEXITED(raw) ? WEXITSTATUS(raw) : WIFSIGNALED(raw) ? -WTERMSIG(raw) : -1000;
    return m_status;
  }
  /// True when it has ended (reaped then).
  bool ended() {
    if (m_reaped) return true;
    int raw = 0;
    if (::waitpid(m_pid, &raw, WNOHANG) != m_pid) return false;
    m_reaped = true;
    m_status = WIFEXITED(raw) ? WEXITSTATUS(raw) : WIFSIGNALED(raw) ? -WTERMSIG(raw) : -1000;
    return true;
  }
  std::string err() const { return slurp(m_cwd / "stderr.txt"); }

 private:
  fs::path m_cwd;
  pid_t m_pid = -1;
  bool m_reaped = false;
  int m_status = -1;
};

/// Waits up to `seconds` for `path` to exist (or the child to end); true when it exists.
inline bool wait_for_file(Child& child, const fs::path& path, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (fs::exists(path)) return true;
    if (child.ended()) return fs::exists(path);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return fs::exists(path);
}

/// True when the run folder `dir` holds a complete run (its run.json says so).
inline bool run_complete(const fs::path& dir) {
  if (!fs::exists(dir / "run.json")) return false;
  return read_json(dir / "run.json").value("status", "") == "complete";
}

/// summary.json without its timings: train_seconds, moves_per_second and, in the physics
/// world, real_time_factor and joint_steps_per_second (wall-clock figures of the session).
inline nlohmann::json summary_without_timings(const fs::path& dir) {
  nlohmann::json j = read_json(dir / "summary.json");
  for (const char* key :
       {"train_seconds", "moves_per_second", "real_time_factor", "joint_steps_per_second"}) {
    j.erase(key);
  }
  return j;
}

/// Two train folders hold the same results: episodes.csv and qtable.bin byte for byte,
/// summary.json timings aside.
inline void expect_same_training(const fs::path& got, const fs::path& want) {
  EXPECT_EQ(slurp(got / "episodes.csv"), slurp(want / "episodes.csv"));
  EXPECT_TRUE(slurp(got / "qtable.bin") == slurp(want / "qtable.bin")) << "qtable.bin differs";
  EXPECT_EQ(summary_without_timings(got), summary_without_timings(want));
  EXPECT_FALSE(fs::exists(got / "checkpoint.bin"));
}

/// `fieldcov ARGS --out ref` run to the end in `dir`; then `ARGS --out run` stopped by SIGINT once
/// its first checkpoint.bin is written (exit 130), and `ARGS --resume run` run to the end. The
/// caller compares dir/run with dir/ref (call it in ASSERT_NO_FATAL_FAILURE).
inline void stop_at_checkpoint_and_resume(const fs::path& dir,
                                          const std::vector<std::string>& args) {
  {
    Child ref(dir, with(args, {"--out", "ref"}));
    ASSERT_EQ(ref.wait(), 0) << ref.err();
  }
  {
    Child child(dir, with(args, {"--out", "run"}));
    ASSERT_TRUE(wait_for_file(child, dir / "run" / "checkpoint.bin", 60.0)) << child.err();
    child.signal(SIGINT);
    ASSERT_EQ(child.wait(), 130) << child.err();
  }
  Child resumed(dir, with(args, {"--resume", "run"}));
  ASSERT_EQ(resumed.wait(), 0) << resumed.err();
}

}  // namespace fieldcov::testing
