#include "study/mpi_sweep.h"

#include <stdexcept>

#include "core/error.h"

#ifdef FIELDCOV_WITH_MPI
#include <mpi.h>

#include <chrono>
#include <climits>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "study/sweep_engine.h"
#endif

namespace fieldcov::study {

bool mpi_built() {
#ifdef FIELDCOV_WITH_MPI
  return true;
#else
  return false;
#endif
}

std::optional<std::string> mpi_launched(const EnvReader& env) {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (const std::optional<std::string> v = env(name)) return std::string(name) + "=" + *v;
  }
  return std::nullopt;
}

#ifndef FIELDCOV_WITH_MPI

int run_sweep_mpi(const SweepOptions&) {
  throw std::logic_error("run_sweep_mpi: this fieldcov was built without MPI");
}

#else

namespace {

using Clock = std::chrono::steady_clock;

// Messages between the ranks (tags). A worker sends REQUEST (no payload) when a thread of its
// is free and gets TRIAL (the trial's index, or -1: no more); it sends RESULT (a trial's file
// and artifacts, or its error) for every trial it got, and DONE (its statistics, or why it
// could not plan the sweep) last.
constexpr int kRequest = 1, kTrial = 2, kResult = 3, kDone = 4;

// Byte buffers: little framing of integers and strings.
void put_u64(std::string& out, std::uint64_t v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(v));
}
void put_str(std::string& out, const std::string& s) {
  put_u64(out, s.size());
  out += s;
}
void put_f64(std::string& out, double v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(v));
}

struct Reader {
  const std::string& in;
  std::size_t at = 0;
  void need(std::size_t n) const {
    if (in.size() - at < n) throw std::runtime_error("MPI sweep: a short message");
  }
  std::uint64_t u64() {
    need(8);
    std::uint64_t v;
    std::memcpy(&v, in.data() + at, 8);
    at += 8;
    return v;
  }
  double f64() {
    need(8);
    double v;
    std::memcpy(&v, in.data() + at, 8);
    at += 8;
    return v;
  }
  std::string str() {
    const std::uint64_t n = u64();
    need(n);
    std::string s = in.substr(at, n);
    at += n;
    return s;
  }
};

// RESULT: index, ok; then the trial (seconds, text, artifacts) or the error message.
std::string encode_result(int index, const ComputedTrial* c, const std::string& error) {
  std::string out;
  put_u64(out, static_cast<std::uint64_t>(index));
  put_u64(out, c != nullptr ? 1 : 0);
  if (c != nullptr) {
    put_f64(out, c->seconds);
    put_str(out, c->text);
    put_u64(out, c->artifacts.size());
    for (const TrialArtifact& a : c->artifacts) {
      put_str(out, a.name);
      put_str(out, a.bytes);
    }
  } else {
    put_str(out, error);
  }
  return out;
}

void send_bytes(const std::string& bytes, int dest, int tag) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX)) {
    throw std::runtime_error("MPI sweep: a trial's files exceed 2 GiB, too large for one message");
  }
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD);
}

std::string recv_bytes(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_BYTE, &count);
  std::string bytes(static_cast<std::size_t>(count), '\0');
  MPI_Recv(bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

// What rank 0 learns of the run.
struct Stats {
  std::int64_t requests = 0;     ///< trial requests served (remote)
  double worker_wait = 0.0;      ///< seconds the workers waited for replies, summed
  std::int64_t remote_trials = 0;
  std::int64_t local_trials = 0;
};

// Rank 0's part while trials are pending: local threads and the remote ranks share one queue.
class Dispatcher {
 public:
  Dispatcher(int ranks, int jobs, Stats& stats) : m_ranks(ranks), m_jobs(jobs), m_stats(stats) {}

  std::int64_t run(const SweepPlan& plan, const std::vector<const TrialSpec*>& pending,
                   const TrialSink& sink) {
    m_ran = true;
    m_pending = &pending;
    auto local = [&] {
      for (;;) {
        const int i = take();
        if (i < 0) return;
        const TrialSpec& t = *pending[static_cast<std::size_t>(i)];
        try {
          const ComputedTrial c = compute_trial(plan, t);
          const std::lock_guard lock(m_store);
          sink.store(t, c);
          ++m_stored;
          ++m_stats.local_trials;
        } catch (const std::exception& e) {
          failed(sink, t, e.what(), std::current_exception());
        }
      }
    };
    {
      std::vector<std::jthread> threads;
      for (int k = 0; k < m_jobs; ++k) threads.emplace_back(local);
      serve(&plan, &sink);
    }
    if (m_error) std::rethrow_exception(m_error);
    return m_stored;
  }

  // Serves the remote ranks until each has sent DONE (replying "no more" to every request when
  // nothing is pending: rank 0 stopped before or without trials to hand out).
  void serve(const SweepPlan* plan, const TrialSink* sink) {
    auto idle = std::chrono::microseconds(20);
    while (m_done < m_ranks - 1) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (!flag) {
        std::this_thread::sleep_for(idle);
        idle = std::min(idle * 2, std::chrono::microseconds(1000));
        continue;
      }
      idle = std::chrono::microseconds(20);
      const std::string bytes = recv_bytes(status);
      const int source = status.MPI_SOURCE;
      if (status.MPI_TAG == kRequest) {
        const int i = sink != nullptr ? take() : -1;
        if (i >= 0) ++m_stats.requests;
        const int reply = i >= 0 ? (*m_pending)[static_cast<std::size_t>(i)]->index : -1;
        MPI_Send(&reply, 1, MPI_INT, source, kTrial, MPI_COMM_WORLD);
      } else if (status.MPI_TAG == kResult && plan != nullptr) {
        try {
          result(*plan, *sink, source, bytes);
        } catch (...) {  // a malformed message: the sweep stops
          const std::lock_guard lock(m_store);
          if (!m_error) m_error = std::current_exception();
          const std::lock_guard q(m_queue);
          m_stop = true;
        }
      } else if (status.MPI_TAG == kDone) {
        ++m_done;
        Reader r{bytes};
        const std::string problem = r.str();
        m_stats.worker_wait += r.f64();
        if (!problem.empty() && sink != nullptr) {  // else rank 0 itself says what is wrong
          std::fprintf(stderr, "fieldcov: warning: MPI rank %d computes nothing: %s\n", source,
                       problem.c_str());
        }
      }
    }
  }

  bool ran() const { return m_ran; }

 private:
  // The next pending trial's position, or -1 when none is left or a trial failed.
  int take() {
    const std::lock_guard lock(m_queue);
    if (m_stop || m_next >= m_pending->size()) return -1;
    return static_cast<int>(m_next++);
  }

  void failed(const TrialSink& sink, const TrialSpec& t, const std::string& message,
              std::exception_ptr error) {
    const std::lock_guard lock(m_store);
    if (sink.fail) sink.fail(t, message);
    if (!m_error) m_error = error;
    const std::lock_guard q(m_queue);
    m_stop = true;
  }

  void result(const SweepPlan& plan, const TrialSink& sink, int source, const std::string& bytes) {
    Reader r{bytes};
    const auto index = static_cast<std::size_t>(r.u64());
    const bool ok = r.u64() == 1;
    if (index >= plan.trials.size()) throw std::runtime_error("MPI sweep: a bad trial index");
    const TrialSpec& t = plan.trials[index];
    if (!ok) {
      const std::string message = "MPI rank " + std::to_string(source) + ": " + r.str();
      failed(sink, t, message, std::make_exception_ptr(std::runtime_error(message)));
      return;
    }
    ComputedTrial c;
    c.seconds = r.f64();
    c.text = r.str();
    const std::uint64_t n = r.u64();
    for (std::uint64_t k = 0; k < n; ++k) {
      TrialArtifact a;
      a.name = r.str();
      a.bytes = r.str();
      c.artifacts.push_back(std::move(a));
    }
    try {
      const std::lock_guard lock(m_store);
      sink.store(t, c);
      ++m_stored;
      ++m_stats.remote_trials;
    } catch (const std::exception& e) {
      failed(sink, t, "MPI rank " + std::to_string(source) + ": " + e.what(),
             std::current_exception());
    }
  }

  int m_ranks, m_jobs;
  Stats& m_stats;
  bool m_ran = false;
  const std::vector<const TrialSpec*>* m_pending = nullptr;
  std::mutex m_queue;  // m_next, m_stop
  std::size_t m_next = 0;
  bool m_stop = false;
  std::mutex m_store;  // the sink, m_error, m_stored
  std::exception_ptr m_error;
  std::int64_t m_stored = 0;
  int m_done = 0;
};

// A rank other than 0: plans the sweep itself, then asks for trials while a thread is free.
void worker(const SweepOptions& o) {
  std::optional<SweepPlan> plan;
  std::string problem;
  try {
    plan = plan_sweep(o.path);
  } catch (const std::exception& e) {
    problem = e.what();
  }
  double wait = 0.0;
  if (plan) {
    std::mutex mutex;
    std::condition_variable cv;
    std::deque<std::string> finished;  // encoded RESULT messages
    std::vector<std::jthread> threads;
    int in_flight = 0;
    bool exhausted = false;
    for (;;) {
      while (!exhausted && in_flight < o.jobs) {
        const auto t0 = Clock::now();
        const int zero = 0;
        MPI_Send(&zero, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
        int index = -1;
        MPI_Recv(&index, 1, MPI_INT, 0, kTrial, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        wait += std::chrono::duration<double>(Clock::now() - t0).count();
        if (index < 0 || static_cast<std::size_t>(index) >= plan->trials.size()) {
          exhausted = true;
          break;
        }
        ++in_flight;
        threads.emplace_back([&, index] {
          const TrialSpec& t = plan->trials[static_cast<std::size_t>(index)];
          std::string message;
          try {
            const ComputedTrial c = compute_trial(*plan, t);
            message = encode_result(index, &c, "");
          } catch (const std::exception& e) {
            message = encode_result(index, nullptr, e.what());
          }
          const std::lock_guard lock(mutex);
          finished.push_back(std::move(message));
          cv.notify_one();
        });
      }
      if (in_flight == 0) break;
      std::string message;
      {
        std::unique_lock lock(mutex);
        cv.wait(lock, [&] { return !finished.empty(); });
        message = std::move(finished.front());
        finished.pop_front();
      }
      send_bytes(message, 0, kResult);
      --in_flight;
    }
  }
  std::string done;
  put_str(done, problem);
  put_f64(done, wait);
  send_bytes(done, 0, kDone);
}

}  // namespace

int run_sweep_mpi(const SweepOptions& o) {
  if (o.shard) {
    throw core::InputError::message({"--shard", 0, 0}, "shard",
                                    "not under mpirun: a shard is a process of its own (a Slurm "
                                    "array task); an MPI job shares the trials among its ranks");
  }
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (rank != 0) {
    try {
      worker(o);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fieldcov: MPI rank %d: %s\n", rank, e.what());
    }
    MPI_Finalize();
    return 0;
  }
  Stats stats;
  Dispatcher dispatcher(size, o.jobs, stats);
  std::exception_ptr error;
  int status = 0;
  try {
    const Executor executor = [&](const SweepPlan& plan,
                                  const std::vector<const TrialSpec*>& pending,
                                  const TrialSink& sink) {
      return dispatcher.run(plan, pending, sink);
    };
    SweepReport report = sweep_with(o, executor);
    report.ranks = size;
    if (!dispatcher.ran()) dispatcher.serve(nullptr, nullptr);
    status = print_sweep_report(o, report);
    if (!o.quiet && stats.requests > 0) {
      std::printf("mpi: %d ranks; trials computed by rank 0's threads %lld, by the other ranks "
                  "%lld; a worker waited %.3f ms per trial request on average\n",
                  size, static_cast<long long>(stats.local_trials),
                  static_cast<long long>(stats.remote_trials),
                  1000.0 * stats.worker_wait / static_cast<double>(stats.requests + size - 1));
    }
  } catch (...) {
    error = std::current_exception();
    // The other ranks still ask for trials and say they are done: answer "no more" until all did.
    try {
      if (!dispatcher.ran()) dispatcher.serve(nullptr, nullptr);
    } catch (...) {
    }
  }
  std::fflush(stdout);
  MPI_Finalize();
  if (error) std::rethrow_exception(error);
  return status;
}

#endif

}  // namespace fieldcov::study
