#include "app/progress.h"

#include <unistd.h>

#include <cstdarg>
#include <cstdio>

#include "app/format.h"

namespace fieldcov::app {

std::string fmt_fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string fmt_printf(const char* format, ...) {
  std::va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string out(static_cast<std::size_t>(n > 0 ? n : 0) + 1, '\0');
  std::vsnprintf(out.data(), out.size(), format, again);
  va_end(again);
  out.pop_back();
  return out;
}

bool Progress::stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

Progress::Progress(std::int64_t total, bool enabled, std::string label)
    : m_total(total > 0 ? total : 1),
      m_enabled(enabled),
      m_label(std::move(label)),
      m_start(std::chrono::steady_clock::now()),
      m_last(m_start - std::chrono::seconds(1)) {}

Progress::~Progress() { finish(); }

void Progress::update(std::int64_t done, const std::string& status) {
  if (!m_enabled) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < m_total && now - m_last < std::chrono::milliseconds(100)) return;
  m_last = now;
  constexpr int kWidth = 30;
  const double frac = static_cast<double>(done) / static_cast<double>(m_total);
  const int fill = static_cast<int>(frac * kWidth);
  std::string bar(static_cast<std::size_t>(fill), '#');
  bar.resize(kWidth, '-');
  const double elapsed = std::chrono::duration<double>(now - m_start).count();
  const double eta = frac > 0 ? elapsed * (1.0 - frac) / frac : 0.0;
  std::fprintf(stderr, "\r\033[K%s [%s] %lld/%lld  %s  eta %.0fs", m_label.c_str(), bar.c_str(),
               static_cast<long long>(done), static_cast<long long>(m_total), status.c_str(), eta);
  std::fflush(stderr);
  m_drawn = true;
}

void Progress::update_inside(std::int64_t done, std::int64_t steps, const std::string& unit) {
  // Called every few hundred joint steps: the clock first, the text only when it is drawn.
  if (!m_enabled || std::chrono::steady_clock::now() - m_last < std::chrono::milliseconds(100))
    return;
  update(done, unit + " " + std::to_string(done + 1) + "/" + std::to_string(m_total) + ", step " +
                   std::to_string(steps));
}

void Progress::finish() {
  if (m_enabled && m_drawn) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  }
  m_drawn = false;
}

}  // namespace fieldcov::app
