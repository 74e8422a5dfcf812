#include "learner/checkpoint.h"

#include <bit>
#include <cstring>
#include <type_traits>

#include "core/error.h"
#include "core/io.h"

namespace fieldcov::learner {

namespace {

constexpr char kMagic[8] = {'F', 'C', 'O', 'V', 'C', 'K', 'P', 'T'};
// Magic, version, size, run digest.
constexpr std::size_t kHeaderBytes = 8 + 4 + 8 + 8;
// Larger parts than these are refused before anything is allocated for them.
constexpr std::uint64_t kMaxText = std::uint64_t{1} << 20;

class Writer {
 public:
  void u8(std::uint8_t v) { m_out.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) { put(v); }
  void u64(std::uint64_t v) { put(v); }
  void i32(std::int32_t v) { put(static_cast<std::uint32_t>(v)); }
  void i64(std::int64_t v) { put(static_cast<std::uint64_t>(v)); }
  void f64(double v) { put(std::bit_cast<std::uint64_t>(v)); }
  void text(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    m_out += s;
  }
  std::string& out() { return m_out; }

 private:
  template <class T>
  void put(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      m_out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
    }
  }
  std::string m_out;
};

class Reader {
 public:
  Reader(const std::string& bytes, std::size_t end, const std::string& name)
      : m_bytes(bytes), m_end(end), m_name(name) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(get<std::uint8_t>()); }
  std::uint32_t u32() { return get<std::uint32_t>(); }
  std::uint64_t u64() { return get<std::uint64_t>(); }
  std::int32_t i32() { return static_cast<std::int32_t>(get<std::uint32_t>()); }
  std::int64_t i64() { return static_cast<std::int64_t>(get<std::uint64_t>()); }
  double f64() { return std::bit_cast<double>(get<std::uint64_t>()); }
  std::string text(const char* what) { return take(u32(), what); }
  std::string bytes(const char* what) { return take(u64(), what); }
  std::size_t at() const { return m_at; }
  [[noreturn]] void fail(const std::string& what) const {
    throw core::InputError::message({m_name, 0, 0}, "checkpoint", what);
  }

 private:
  template <class T>
  T get() {
    need(sizeof(T), "a field");
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      v = static_cast<T>(
          v |
          static_cast<T>(static_cast<T>(static_cast<unsigned char>(m_bytes[m_at + i])) << (8 * i)));
    }
    m_at += sizeof(T);
    return v;
  }
  std::string take(std::uint64_t n, const char* what) {
    need(n, what);
    std::string s = m_bytes.substr(m_at, static_cast<std::size_t>(n));
    m_at += static_cast<std::size_t>(n);
    return s;
  }
  void need(std::uint64_t n, const char* what) const {
    if (n > m_end - m_at) fail(std::string("truncated inside ") + what);
  }
  const std::string& m_bytes;
  std::size_t m_end;
  const std::string& m_name;
  std::size_t m_at = 0;
};

// Every field of an episode's stats, in record order, passed to f (the writer's and the
// reader's one list).
template <class Stats, class F>
void episode_fields(Stats& e, F&& f) {
  f(e.episode);
  f(e.steps);
  f(e.reward);
  f(e.epsilon);
  f(e.covered);
  f(e.target);
  f(e.q_states);
  f(e.completed);
  f(e.physics);
  f(e.sim_time_s);
  f(e.collisions);
  f(e.energy_j);
  f(e.failed_primitives);
  f(e.cycle_after);
  f(e.cycle_period);
  // Version 2: the turning figures and the study metrics' scalars (issue 15).
  f(e.turn_time_s);
  f(e.turn_energy_j);
  f(e.detail);
  f(e.redundant_cells);
  f(e.move_failures.blocked);
  f(e.move_failures.robot);
  f(e.move_failures.corner);
  f(e.move_failures.stalled);
  f(e.move_failures.timed_out);
  f(e.messages);
  f(e.bytes);
  f(e.failed_robots);
  f(e.lost_cells);
}

// The study metrics' per-robot and per-step lists, after an episode's fixed fields: u32 count,
// then the values (path: f64; idle: i64; trace: i64 step, f64 seconds, i32 covered).
void write_lists(Writer& w, const EpisodeStats& e) {
  w.u32(static_cast<std::uint32_t>(e.path.size()));
  for (const double p : e.path) w.f64(p);
  w.u32(static_cast<std::uint32_t>(e.idle.size()));
  for (const std::int64_t i : e.idle) w.i64(i);
  w.u32(static_cast<std::uint32_t>(e.trace.size()));
  for (const env::CoveragePoint& p : e.trace) {
    w.i64(p.step);
    w.f64(p.sim_time_s);
    w.i32(p.covered);
  }
}

// A list's count, refused when its items (of `item_bytes` each) cannot all be in what is left.
std::uint32_t list_count(Reader& r, std::size_t item_bytes, std::size_t end, const char* what) {
  const std::uint32_t n = r.u32();
  if (std::uint64_t{n} * item_bytes > end - r.at()) r.fail(std::string("truncated inside ") + what);
  return n;
}

void read_lists(Reader& r, std::size_t end, EpisodeStats& e) {
  e.path.resize(list_count(r, 8, end, "an episode's path lengths"));
  for (double& p : e.path) p = r.f64();
  e.idle.resize(list_count(r, 8, end, "an episode's idle steps"));
  for (std::int64_t& i : e.idle) i = r.i64();
  e.trace.resize(list_count(r, 20, end, "an episode's coverage curve"));
  for (env::CoveragePoint& p : e.trace) {
    p.step = r.i64();
    p.sim_time_s = r.f64();
    p.covered = r.i32();
  }
}

void write_episode(Writer& w, const EpisodeStats& e) {
  episode_fields(e, [&](const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, bool>) {
      w.u8(v ? 1 : 0);
    } else if constexpr (std::is_same_v<T, double>) {
      w.f64(v);
    } else if constexpr (std::is_same_v<T, int>) {
      w.i32(v);
    } else {
      w.u64(static_cast<std::uint64_t>(v));
    }
  });
  write_lists(w, e);
}

EpisodeStats read_episode(Reader& r, std::size_t end) {
  EpisodeStats e;
  episode_fields(e, [&](auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, bool>) {
      v = r.u8() != 0;
    } else if constexpr (std::is_same_v<T, double>) {
      v = r.f64();
    } else if constexpr (std::is_same_v<T, int>) {
      v = r.i32();
    } else {
      v = static_cast<T>(r.u64());
    }
  });
  read_lists(r, end, e);
  return e;
}

// The size the header states, after checking the magic and the version.
std::uint64_t header_size(const std::string& head, const std::string& name) {
  auto fail = [&](const std::string& what) {
    throw core::InputError::message({name, 0, 0}, "checkpoint", what);
  };
  if (head.size() < kHeaderBytes || std::memcmp(head.data(), kMagic, sizeof(kMagic)) != 0)
    fail("not a fieldcov checkpoint (no FCOVCKPT header)");
  Reader h(head, kHeaderBytes, name);
  for (std::size_t i = 0; i < sizeof(kMagic); ++i) h.u8();
  const std::uint32_t version = h.u32();
  if (version != kCheckpointVersion)
    fail("format version " + std::to_string(version) + ", this fieldcov reads version " +
         std::to_string(kCheckpointVersion) +
         (version < kCheckpointVersion
              ? " (written by an older fieldcov, whose episode records lack the turning and "
                "study figures: continue the run with that fieldcov, or start it again)"
              : ""));
  return h.u64();
}

}  // namespace

void write_checkpoint(const core::ByteSink& sink, const std::string& run_text,
                      const TrainPoint& point, const AnyQTable& table) {
  Writer w;
  for (const char c : kMagic) w.u8(static_cast<std::uint8_t>(c));
  w.u32(kCheckpointVersion);
  w.u64(0);  // the size, filled in below
  w.u64(core::digest64(run_text));
  w.text(run_text);
  w.u32(static_cast<std::uint32_t>(point.done));
  w.f64(point.epsilon);
  w.i64(point.result.moves);
  w.f64(point.train_seconds);
  w.text(point.rng.state());
  w.u32(kEpisodeRecordBytes);
  FIELDCOV_ASSERT(point.result.episodes.size() == static_cast<std::size_t>(point.done));
  for (const EpisodeStats& e : point.result.episodes) write_episode(w, e);
  // The table's bytes with their length in front (as Reader::bytes reads them), streamed.
  const std::uint64_t table_bytes = serialized_qtable_bytes(table);
  w.u64(table_bytes);
  std::string& head = w.out();
  const std::uint64_t size = head.size() + table_bytes + 8;
  for (std::size_t i = 0; i < 8; ++i) head[12 + i] = static_cast<char>((size >> (8 * i)) & 0xff);
  core::Digest64 digest;
  digest.add(head.data(), head.size());
  sink(head.data(), head.size());
  std::uint64_t streamed = 0;
  stream_qtable(table, [&](const char* data, std::size_t n) {
    digest.add(data, n);
    sink(data, n);
    streamed += n;
  });
  FIELDCOV_ASSERT(streamed == table_bytes);
  char trailer[8];
  const std::uint64_t d = digest.value();
  for (std::size_t i = 0; i < 8; ++i) trailer[i] = static_cast<char>((d >> (8 * i)) & 0xff);
  sink(trailer, sizeof(trailer));
}

std::string serialize_checkpoint(const std::string& run_text, const TrainPoint& point,
                                 const AnyQTable& table) {
  std::string out;
  write_checkpoint([&out](const char* data, std::size_t n) { out.append(data, n); }, run_text,
                   point, table);
  return out;
}

Checkpoint parse_checkpoint(const std::string& bytes, const std::string& name) {
  const std::uint64_t size = header_size(bytes.substr(0, kHeaderBytes), name);
  Reader r(bytes, bytes.size(), name);
  if (size != bytes.size())
    r.fail("the header states " + std::to_string(size) + " bytes, the file has " +
           std::to_string(bytes.size()));
  if (bytes.size() < kHeaderBytes + 8) r.fail("truncated");
  Reader trailer(bytes, bytes.size(), name);
  for (std::size_t i = 0; i < bytes.size() - 8; ++i) trailer.u8();
  if (trailer.u64() != core::digest64(bytes.substr(0, bytes.size() - 8)))
    r.fail("its digest does not match its contents (a damaged file)");
  Reader body(bytes, bytes.size() - 8, name);
  for (std::size_t i = 0; i < kHeaderBytes - 8; ++i) body.u8();
  Checkpoint c;
  c.run_digest = body.u64();
  c.run_text = body.text("the run description");
  if (c.run_text.size() > kMaxText) body.fail("the run description is too long");
  const std::uint32_t done = body.u32();
  c.progress.epsilon = body.f64();
  c.progress.moves = body.i64();
  c.progress.train_seconds = body.f64();
  c.progress.rng = body.text("the random stream");
  if (core::Rng probe(0, "probe"); !probe.set_state(c.progress.rng))
    body.fail("the random stream's state is not one");
  if (body.u32() != kEpisodeRecordBytes) body.fail("episode records of another size");
  if (std::uint64_t{done} * kEpisodeRecordBytes > bytes.size())
    body.fail("more episodes than the file holds");
  c.progress.episodes.reserve(done);
  for (std::uint32_t i = 0; i < done; ++i)
    c.progress.episodes.push_back(read_episode(body, bytes.size() - 8));
  const std::string table = body.bytes("the table");
  c.table = load_qtable_bytes(table, name + " (its table)");
  if (body.at() != bytes.size() - 8) body.fail("bytes after the table");
  if (c.run_digest != core::digest64(c.run_text)) body.fail("the run digest does not match");
  return c;
}

Checkpoint load_checkpoint(const std::string& path) {
  const std::uint64_t size =
      header_size(core::read_file_head(path, kHeaderBytes, "checkpoint"), path);
  const std::uint64_t actual = core::input_file_size(path, "checkpoint");
  if (size != actual) {
    throw core::InputError::message({path, 0, 0}, "checkpoint",
                                    "the header states " + std::to_string(size) +
                                        " bytes, the file has " + std::to_string(actual) +
                                        " (a truncated or damaged checkpoint)");
  }
  return parse_checkpoint(core::read_file_bounded(path, size, "checkpoint"), path);
}

}  // namespace fieldcov::learner
