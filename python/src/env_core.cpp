#include "env_core.h"

#include <algorithm>

#include "core/error.h"

namespace fieldcov::python {

LoadedScenario load(const std::string& path,
                    const std::vector<std::pair<std::string, std::string>>& overrides, int robots,
                    int delta) {
  LoadedScenario out;
  out.path = path;
  // As the CLI orders them: --robots, --delta, then every --set.
  if (robots > 0)
    out.overrides.push_back(
        {"robots.count", std::to_string(robots), "robots=" + std::to_string(robots)});
  if (delta > 0)
    out.overrides.push_back(
        {"sensing.radius", std::to_string(delta), "delta=" + std::to_string(delta)});
  for (const auto& [key, value] : overrides) out.overrides.push_back({key, value, ""});
  out.scenario = core::load_scenario(path, out.overrides);
  return out;
}

bool seeded_layout(const core::Scenario& scenario) {
  return scenario.field.has_random_layout() || scenario.robots.placement == core::Placement::Random;
}

bool parse_world(const std::string& world) {
  if (world == "grid") return false;
  if (world == "physics") return true;
  throw core::InputError({"world", 0, 0}, "world", "grid or physics", "'" + world + "'");
}

void mask_from_window(const std::uint8_t* window, int side, int actions, std::uint8_t* mask) {
  const int c = side / 2;
  const auto at = [&](int dcol, int drow) {
    return static_cast<discretizer::CellType>(window[(c + drow) * side + (c + dcol)]);
  };
  const auto enterable = [](discretizer::CellType t) {
    return t == discretizer::CellType::Uncovered || t == discretizer::CellType::Covered ||
           t == discretizer::CellType::Unknown;
  };
  const auto corner = [](discretizer::CellType t) {
    return t != discretizer::CellType::Obstacle && t != discretizer::CellType::OutOfBounds;
  };
  for (int a = 0; a < actions; ++a) {
    const int dc = env::kActionDCol[a];
    const int dr = env::kActionDRow[a];
    bool ok = enterable(at(dc, dr));
    if (a >= 4) ok = ok && corner(at(dc, 0)) && corner(at(0, dr));
    mask[a] = ok ? 1 : 0;
  }
}

namespace {

template <class World>
std::shared_ptr<const World> make_world(const core::Scenario& s) {
  return std::make_shared<const World>(s);
}

}  // namespace

template <class World>
EnvCore<World>::EnvCore(const LoadedScenario& s, std::optional<std::uint64_t> layout_seed)
    : m_loaded(s) {
  build(layout_seed);
  m_world->reset(m_state);
}

template <class World>
void EnvCore<World>::build(std::optional<std::uint64_t> layout_seed) {
  if (m_world && (!layout_seed || !seeded_layout(m_loaded.scenario))) return;
  m_scenario = layout_seed && seeded_layout(m_loaded.scenario)
                   ? core::with_layout_seed(m_loaded.scenario, *layout_seed)
                   : m_loaded.scenario;
  m_world = make_world<World>(m_scenario);
  m_rewards.assign(static_cast<std::size_t>(m_world->robots()), 0.0);
}

template <class World>
void EnvCore<World>::reset(std::optional<std::uint64_t> layout_seed) {
  build(layout_seed);
  m_world->reset(m_state);
  std::fill(m_rewards.begin(), m_rewards.end(), 0.0);
  ++m_episode;
}

template <class World>
bool EnvCore<World>::step(std::span<const env::Action> actions) {
  return m_world->step(m_state, actions, m_rewards);
}

template class EnvCore<env::GridWorld>;
template class EnvCore<env::PhysicsCoverageWorld>;

// --- Pool ---

Pool::Pool(int threads) : m_threads(std::max(1, threads)) {
  for (int i = 1; i < m_threads; ++i) m_workers.emplace_back([this, i] { worker(i); });
}

Pool::~Pool() {
  {
    std::lock_guard lock(m_mutex);
    m_stop = true;
  }
  m_start.notify_all();
  for (std::thread& t : m_workers) t.join();
}

void Pool::worker(int index) {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(int, int)>* job = nullptr;
    int n = 0;
    {
      std::unique_lock lock(m_mutex);
      m_start.wait(lock, [&] { return m_stop || m_generation != seen; });
      if (m_stop) return;
      seen = m_generation;
      job = m_job;
      n = m_n;
    }
    const int begin = static_cast<int>(static_cast<std::int64_t>(n) * index / m_threads);
    const int end = static_cast<int>(static_cast<std::int64_t>(n) * (index + 1) / m_threads);
    if (begin < end) (*job)(begin, end);
    {
      std::lock_guard lock(m_mutex);
      if (--m_pending == 0) m_done.notify_one();
    }
  }
}

void Pool::run(int n, const std::function<void(int, int)>& f) {
  if (m_threads == 1 || n <= 1) {
    if (n > 0) f(0, n);
    return;
  }
  {
    std::lock_guard lock(m_mutex);
    m_job = &f;
    m_n = n;
    m_pending = m_threads - 1;
    ++m_generation;
  }
  m_start.notify_all();
  const int end = static_cast<int>(static_cast<std::int64_t>(n) / m_threads);
  if (end > 0) f(0, end);
  std::unique_lock lock(m_mutex);
  m_done.wait(lock, [&] { return m_pending == 0; });
  m_job = nullptr;
}

// --- VectorCore ---

template <class World>
VectorCore<World>::VectorCore(const LoadedScenario& s, int copies, int threads,
                              std::int64_t max_steps)
    : m_loaded(s), m_max_steps(max_steps), m_pool(threads) {
  const auto world = make_world<World>(s.scenario);
  m_worlds.assign(static_cast<std::size_t>(copies), world);
  m_states.resize(static_cast<std::size_t>(copies));
  m_robots = world->robots();
  m_side = 2 * world->delta() + 1;
  m_actions = world->actions();
  const auto K = static_cast<std::size_t>(copies);
  const auto N = static_cast<std::size_t>(m_robots);
  observations.assign(K * N * static_cast<std::size_t>(m_side * m_side), 0);
  rewards.assign(K * N, 0.0);
  terminations.assign(K, 0);
  truncations.assign(K, 0);
  cells.assign(K * N * 2, 0);
  covered.assign(K, 0);
  steps.assign(K, 0);
  episodes.assign(K, 0);
  m_needs_reset.assign(K, 1);
}

template <class World>
void VectorCore<World>::fill(int k) {
  const World& w = *m_worlds[static_cast<std::size_t>(k)];
  const auto& s = m_states[static_cast<std::size_t>(k)];
  const std::size_t cells_per = static_cast<std::size_t>(m_side * m_side);
  std::uint8_t* obs = observations.data() + static_cast<std::size_t>(k) * m_robots * cells_per;
  std::int32_t* cell = cells.data() + static_cast<std::size_t>(k) * m_robots * 2;
  for (int i = 0; i < m_robots; ++i) {
    Reader<World>::window(w, s, i, obs + i * cells_per);
    const core::Cell c = w.cell_of(s, i);
    cell[2 * i] = c.col;
    cell[2 * i + 1] = c.row;
  }
  covered[static_cast<std::size_t>(k)] = w.covered(s);
  steps[static_cast<std::size_t>(k)] = s.steps;
}

template <class World>
void VectorCore<World>::reset_copy(int k) {
  const auto ks = static_cast<std::size_t>(k);
  m_worlds[ks]->reset(m_states[ks]);
  m_needs_reset[ks] = 0;
  terminations[ks] = 0;
  truncations[ks] = 0;
  ++episodes[ks];
  std::fill_n(rewards.begin() + static_cast<std::ptrdiff_t>(ks * m_robots), m_robots, 0.0);
  fill(k);
}

template <class World>
void VectorCore<World>::reset(const std::vector<std::uint64_t>* seeds) {
  if (seeds != nullptr && seeded_layout(m_loaded.scenario)) {
    // A layout per copy, built on the pool (world construction rasterises the field).
    m_pool.run(copies(), [&](int begin, int end) {
      for (int k = begin; k < end; ++k) {
        m_worlds[static_cast<std::size_t>(k)] = make_world<World>(
            core::with_layout_seed(m_loaded.scenario, (*seeds)[static_cast<std::size_t>(k)]));
      }
    });
  }
  std::fill(episodes.begin(), episodes.end(), 0);
  m_pool.run(copies(), [&](int begin, int end) {
    for (int k = begin; k < end; ++k) reset_copy(k);
  });
}

template <class World>
void VectorCore<World>::step(const std::int64_t* actions) {
  m_pool.run(copies(), [&](int begin, int end) {
    std::array<env::Action, core::limits::kMaxRobots> act;
    for (int k = begin; k < end; ++k) {
      const auto ks = static_cast<std::size_t>(k);
      if (m_needs_reset[ks]) {
        reset_copy(k);
        continue;
      }
      const std::int64_t* a = actions + ks * m_robots;
      for (int i = 0; i < m_robots; ++i) act[static_cast<std::size_t>(i)] = static_cast<env::Action>(a[i]);
      const bool done = m_worlds[ks]->step(
          m_states[ks], std::span<const env::Action>(act.data(), static_cast<std::size_t>(m_robots)),
          std::span<double>(rewards.data() + ks * m_robots, static_cast<std::size_t>(m_robots)));
      terminations[ks] = done ? 1 : 0;
      truncations[ks] = !done && m_states[ks].steps >= m_max_steps ? 1 : 0;
      m_needs_reset[ks] = terminations[ks] | truncations[ks];
      fill(k);
    }
  });
}

template class VectorCore<env::GridWorld>;
template class VectorCore<env::PhysicsCoverageWorld>;

}  // namespace fieldcov::python
