#pragma once
// A lowered file size limit for tests of writes the file system refuses.
#include <signal.h>
#include <sys/resource.h>

namespace fieldcov::testing {

/// Lowers this process's file size limit (RLIMIT_FSIZE) to `bytes` and ignores SIGXFSZ, so that
/// a write past the limit fails (EFBIG) instead of killing the process; restores both when it
/// goes out of scope. Not active when the hard limit is already below 4 MiB (skip the test).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    if (::getrlimit(RLIMIT_FSIZE, &m_old) != 0) return;
    if (m_old.rlim_max != RLIM_INFINITY && m_old.rlim_max < (rlim_t{1} << 22)) return;
    m_handler = ::signal(SIGXFSZ, SIG_IGN);
    rlimit lowered = m_old;
    lowered.rlim_cur = bytes;
    m_active = ::setrlimit(RLIMIT_FSIZE, &lowered) == 0;
    if (!m_active) ::signal(SIGXFSZ, m_handler);
  }
  ~FileSizeLimit() {
    if (!m_active) return;
    ::setrlimit(RLIMIT_FSIZE, &m_old);
    ::signal(SIGXFSZ, m_handler);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

  bool active() const { return m_active; }

 private:
  rlimit m_old{};
  void (*m_handler)(int) = SIG_DFL;
  bool m_active = false;
};

}  // namespace fieldcov::testing
