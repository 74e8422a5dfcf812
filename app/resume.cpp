#include "app/resume.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "app/format.h"
#include "core/error.h"
#include "core/io.h"
#include "core/run_dir.h"
#include "core/version.h"

namespace fieldcov::app {

namespace {

std::atomic<int> g_signal{0};

extern "C" void on_stop_signal(int signal) {
  int none = 0;
  if (!g_signal.compare_exchange_strong(none, signal)) _exit(stopped_exit_status(signal));
}

struct sigaction g_old_int, g_old_term;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

StopSignals::StopSignals() {
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &g_old_int);
  sigaction(SIGTERM, &action, &g_old_term);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

int StopSignals::received() { return g_signal.load(); }

CheckpointEvery parse_checkpoint_every(const std::string& text) {
  auto fail = [&]() -> CheckpointEvery {
    throw core::InputError({"--checkpoint-every", 0, 0}, "checkpoint-every",
                           "a number of episodes (N >= 1) or of seconds (30s)", "'" + text + "'");
  };
  if (text.empty()) return fail();
  const bool seconds = text.back() == 's';
  const std::string number = seconds ? text.substr(0, text.size() - 1) : text;
  if (number.empty() || number.find_first_not_of("0123456789.") != std::string::npos) return fail();
  if (!seconds && number.find('.') != std::string::npos) return fail();
  CheckpointEvery every;
  try {
    std::size_t used = 0;
    if (seconds) {
      every.episodes = 0;
      every.seconds = std::stod(number, &used);
      if (used != number.size() || !(every.seconds > 0.0)) return fail();
    } else {
      const long long n = std::stoll(number, &used);
      if (used != number.size() || n < 1 || n > 1000000000) return fail();
      every.episodes = static_cast<int>(n);
      every.seconds = 0.0;
    }
  } catch (const std::logic_error&) {
    return fail();
  }
  return every;
}

std::string train_run_text(const RunOptions& o, std::uint64_t field_hash) {
  std::string sets;
  for (const std::string& s : o.sets) sets += (sets.empty() ? "" : " ") + s;
  auto opt = [](const std::optional<int>& v) { return v ? std::to_string(*v) : std::string("-"); };
  const std::string scenario = core::read_file_bounded(o.scenario, std::uint64_t{64} << 20,
                                                       "scenario");
  return "fieldcov " + std::string(kVersion) + "\n" +
         "scenario digest " + core::digest_hex(scenario) + "\n" +
         "field raster " + fmt_printf("%016llx", static_cast<unsigned long long>(field_hash)) +
         "\n" + "world " + o.world + "\n" + "robots " + opt(o.robots) + "\n" + "delta " +
         opt(o.delta) + "\n" + "episodes " + opt(o.episodes) + "\n" + "seed " +
         std::to_string(o.seed) + "\n" + "learner " + o.learner + "\n" + "layouts " +
         opt(o.layouts) + "\n" + "set " + (sets.empty() ? "-" : sets) + "\n";
}

std::string eval_run_text(const RunOptions& o, const std::string& policy, double epsilon,
                          const std::optional<std::int64_t>& max_steps, std::uint64_t field_hash) {
  const bool builtin = policy == "random" || policy == "frontier" || policy == "planner";
  const std::string policy_text =
      builtin ? policy
              : "digest " + core::digest_hex(core::read_file_bounded(
                                policy, std::uint64_t{4} << 30, "policy"));
  auto opt = [](const auto& v) { return v ? std::to_string(*v) : std::string("-"); };
  return "fieldcov eval\n" + train_run_text(o, field_hash) + "policy " + policy_text + "\n" +
         "epsilon " + fmt_printf("%.17g", epsilon) + "\n" + "max steps " + opt(max_steps) + "\n" +
         "layout seed " + opt(o.layout_seed) + "\n";
}

std::optional<learner::Checkpoint> checkpoint_to_resume(const std::string& dir,
                                                        const std::string& run_text) {
  const std::string path = (std::filesystem::path(dir) / kCheckpointFile).string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  learner::Checkpoint c = learner::load_checkpoint(path);
  if (c.run_text == run_text) return c;
  // Name the lines that differ: "seed 1 (the checkpoint's) against seed 2 (this run's)".
  const std::vector<std::string> was = lines_of(c.run_text), now = lines_of(run_text);
  std::string diff;
  for (std::size_t i = 0; i < std::max(was.size(), now.size()); ++i) {
    const std::string a = i < was.size() ? was[i] : "", b = i < now.size() ? now[i] : "";
    if (a == b) continue;
    diff += (diff.empty() ? "" : "; ") + ("'" + a + "' there, '" + b + "' here");
  }
  throw core::InputError::message(
      {path, 0, 0}, "checkpoint",
      "written for another run (" + diff +
          "): resume with the scenario and flags of the interrupted run, or train into "
          "another --out");
}

Checkpointer::Checkpointer(core::RunDir& dir, std::string run_text, CheckpointEvery every,
                           const learner::AnyQTable& table)
    : m_dir(dir),
      m_run_text(std::move(run_text)),
      m_every(every),
      m_table(table),
      m_last(std::chrono::steady_clock::now()) {}

bool Checkpointer::at_boundary(const learner::TrainPoint& point) {
  const int signal = StopSignals::received();
  const auto now = std::chrono::steady_clock::now();
  const bool due =
      m_every.episodes > 0
          ? point.done % m_every.episodes == 0
          : std::chrono::duration<double>(now - m_last).count() >= m_every.seconds;
  if (!due && signal == 0) return false;
  // Streamed: a checkpoint of a table of millions of states is not built in memory first.
  core::write_file_atomic_stream(m_dir.path(kCheckpointFile), [&](const core::ByteSink& sink) {
    learner::write_checkpoint(sink, m_run_text, point, m_table);
  });
  m_last = std::chrono::steady_clock::now();
  ++m_written;
  if (signal != 0) m_signal = signal;
  return signal != 0;
}

void remove_checkpoint(core::RunDir& dir) {
  std::error_code ec;
  std::filesystem::remove(dir.path(kCheckpointFile), ec);
}

}  // namespace fieldcov::app
