#pragma once
// A progress bar on stderr, shown only when stderr is a terminal and not silenced.
#include <chrono>
#include <cstdint>
#include <string>

namespace fieldcov::app {

/// Redraws at most ten times a second; finish() clears the line.
class Progress {
 public:
  /// `total` units of work; `enabled` false makes every call a no-op.
  Progress(std::int64_t total, bool enabled, std::string label);
  ~Progress();
  /// Reports `done` units finished, with a short status text after the bar.
  void update(std::int64_t done, const std::string& status);
  /// Inside unit `done + 1` (an episode): its joint steps so far, as "episode e/E, step s"
  /// (`unit` names the units).
  void update_inside(std::int64_t done, std::int64_t steps, const std::string& unit = "episode");
  void finish();
  /// Whether the bar is shown (a disabled bar needs no hooks).
  bool enabled() const { return m_enabled; }

  /// True when stderr is a terminal.
  static bool stderr_is_terminal();

 private:
  std::int64_t m_total;
  bool m_enabled;
  bool m_drawn = false;
  std::string m_label;
  std::chrono::steady_clock::time_point m_start;
  std::chrono::steady_clock::time_point m_last;
};

}  // namespace fieldcov::app
