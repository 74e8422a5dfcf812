#include "env/physics_world.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/rng.h"
#include "env/grid_world.h"
#include "support/paper_field.h"

namespace fieldcov::env {
namespace {

using discretizer::CellType;

constexpr Action kL = Action::Left;
constexpr Action kU = Action::Up;
constexpr Action kR = Action::Right;
constexpr Action kD = Action::Down;

// Index in key order of the window cell at offset (dc, dr) for radius delta.
int key_index(int dc, int dr, int delta) {
  const int side = 2 * delta + 1;
  const int i = (dr + delta) * side + (dc + delta);
  return i > side * side / 2 ? i - 1 : i;
}

std::vector<CellType> window_of(const PhysicsCoverageWorld& w, const PhysicsCoverageState& s,
                                int robot) {
  std::vector<CellType> cells(static_cast<std::size_t>(discretizer::key_cells(w.delta())));
  w.window(s, robot, cells);
  return cells;
}

PhysicsCoverageConfig config(int robots, int delta = 0) {
  PhysicsCoverageConfig c;
  c.robots = robots;
  c.delta = delta;
  return c;
}

// FNV-1a over raw bytes.
std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}
template <typename T>
std::uint64_t fnv_of(std::uint64_t h, const T& v) {
  return fnv(h, &v, sizeof(v));
}

TEST(PhysicsCoverageWorld, CorridorRewardsByHand) {
  // Three free cells in a row; one robot at the left end.
  const core::Scenario s =
      testing::map_scenario("#####\n#1..#\n#####\n", "[sensing]\nradius = 1\n");
  const PhysicsCoverageWorld w(s);
  EXPECT_EQ(w.target_cells(), 3);
  PhysicsCoverageState st;
  w.reset(st);
  EXPECT_EQ(w.covered(st), 1);
  EXPECT_EQ(st.visits[w.to_padded({1, 1})], 1);
  std::array<double, 1> r{};

  // Right: the next cell is new.
  EXPECT_FALSE(w.step(st, std::array{kR}, r));
  EXPECT_EQ(r[0], 10.0);
  EXPECT_EQ(w.cell_of(st, 0), (core::Cell{2, 1}));
  EXPECT_EQ(st.visits[w.to_padded({2, 1})], 1);
  EXPECT_EQ(st.first_robot[w.to_padded({2, 1})], 1);
  EXPECT_EQ(w.covered(st), 2);
  EXPECT_EQ(st.metrics.failed_primitives, 0);

  // Up into the wall: the primitive fails, the robot is back in its cell, scored -visits.
  EXPECT_FALSE(w.step(st, std::array{kU}, r));
  EXPECT_EQ(r[0], -1.0);
  EXPECT_EQ(w.cell_of(st, 0), (core::Cell{2, 1}));
  EXPECT_FALSE(st.last.robots[0].arrived);
  EXPECT_EQ(st.visits[w.to_padded({2, 1})], 2);
  EXPECT_EQ(st.metrics.failed_primitives, 1);
  EXPECT_GE(st.metrics.collisions, 1);

  // Again: now -2.
  EXPECT_FALSE(w.step(st, std::array{kD}, r));
  EXPECT_EQ(r[0], -2.0);

  // Right to the last cell: +10 and done.
  EXPECT_TRUE(w.step(st, std::array{kR}, r));
  EXPECT_EQ(r[0], 10.0);
  EXPECT_TRUE(w.is_done(st));
  EXPECT_EQ(w.covered(st), 3);
  EXPECT_EQ(st.steps, 4);
  EXPECT_GT(st.metrics.sim_time_s, 4.0);  // about 2 s per primitive at 1 m/s, 2 m/s^2
  EXPECT_GT(st.metrics.energy_j, 0.0);

  // A reset starts over.
  w.reset(st);
  EXPECT_EQ(w.covered(st), 1);
  EXPECT_EQ(st.steps, 0);
  EXPECT_EQ(st.metrics, PhysicsMetrics{});
}

TEST(PhysicsCoverageWorld, SweptCoverageAndTermination) {
  // Two robots drive at each other into the middle cell: they meet inside it, stall and drive
  // back. Neither ends in the middle, yet both centres entered it, so it is covered and the
  // episode is done.
  const core::Scenario s =
      testing::map_scenario("#####\n#1.2#\n#####\n", "[sensing]\nradius = 1\n");
  const PhysicsCoverageWorld w(s);
  PhysicsCoverageState st;
  w.reset(st);
  EXPECT_EQ(w.covered(st), 2);
  std::array<double, 2> r{};
  EXPECT_TRUE(w.step(st, std::array{kR, kL}, r));
  EXPECT_EQ(w.cell_of(st, 0), (core::Cell{1, 1}));
  EXPECT_EQ(w.cell_of(st, 1), (core::Cell{3, 1}));
  EXPECT_EQ(r[0], -1.0);  // scored on their own cells (visit count 1)
  EXPECT_EQ(r[1], -1.0);
  EXPECT_EQ(st.visits[w.to_padded({1, 1})], 2);
  EXPECT_EQ(st.visits[w.to_padded({3, 1})], 2);
  EXPECT_EQ(st.visits[w.to_padded({2, 1})], 2);  // entered by both
  EXPECT_EQ(st.first_robot[w.to_padded({2, 1})], 1);
  EXPECT_EQ(st.metrics.failed_primitives, 2);
  EXPECT_GE(st.last.robot_robot_contacts, 1);
  EXPECT_EQ(w.covered(st), 3);
}

TEST(PhysicsCoverageWorld, EveryReportedSweptCellIsCovered) {
  const PhysicsCoverageWorld w(testing::paper_scenario());
  PhysicsCoverageState st;
  w.reset(st);
  core::Rng rng(5, "exploration");
  std::vector<Action> a(3);
  std::vector<double> r(3);
  for (int k = 0; k < 40 && !w.is_done(st); ++k) {
    for (auto& x : a) x = static_cast<Action>(rng.below(4));
    w.step(st, a, r);
    for (const auto& out : st.last.robots) {
      for (const core::Cell& c : out.swept) EXPECT_GT(st.visits[w.to_padded(c)], 0);
    }
  }
}

// Joint actions that cannot make two robots interact: no robot drives into a cell another robot
// is in or drives to, so the grid world's refusals are exactly the walls and obstacles.
std::vector<Action> independent_actions(const GridWorld& g, const GridState& gs, core::Rng& rng) {
  const int n = g.robots();
  for (;;) {
    std::vector<Action> a(n);
    std::vector<core::Cell> to(n);
    for (int i = 0; i < n; ++i) {
      a[i] = static_cast<Action>(rng.below(4));
      const core::Cell c = g.cell_of(gs, i);
      to[i] = {c.col + kActionDCol[static_cast<int>(a[i])],
               c.row + kActionDRow[static_cast<int>(a[i])]};
    }
    bool ok = true;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (i != j && (to[i] == to[j] || to[i] == g.cell_of(gs, j))) ok = false;
      }
    }
    if (ok) return a;
  }
}

TEST(PhysicsCoverageWorld, SquareObservationEqualsTheGridWorlds) {
  const core::Scenario s = testing::paper_scenario();
  const GridWorld g(s);
  const PhysicsCoverageWorld p(s);
  GridState gs;
  PhysicsCoverageState ps;
  g.reset(gs);
  p.reset(ps);
  core::Rng rng(11, "exploration");
  std::vector<double> gr(3), pr(3);
  for (int k = 0; k <= 25; ++k) {
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(g.cell_of(gs, i), p.cell_of(ps, i)) << "step " << k;
      EXPECT_EQ((g.observe<1, 24>(gs, i)), (p.observe<1, 24>(ps, i))) << "step " << k;
      EXPECT_EQ((g.observe<1>(gs, i)), (p.observe<1>(ps, i))) << "step " << k;
    }
    EXPECT_EQ(g.covered(gs), p.covered(ps));
    if (k > 0) {
      EXPECT_EQ(gr, pr) << "step " << k;
    }
    const std::vector<Action> a = independent_actions(g, gs, rng);
    g.step(gs, a, gr);
    p.step(ps, a, pr);
  }
  EXPECT_GT(ps.metrics.failed_primitives, 0);  // some moves went into walls
}

TEST(PhysicsCoverageWorld, Delta3ObservationEqualsTheGridWorlds) {
  const core::Scenario s = testing::paper_scenario();
  const GridWorld g(s, {.robots = 2, .delta = 3});
  const PhysicsCoverageWorld p(s, config(2, 3));
  GridState gs;
  PhysicsCoverageState ps;
  g.reset(gs);
  p.reset(ps);
  core::Rng rng(3, "exploration");
  std::vector<double> gr(2), pr(2);
  for (int k = 0; k <= 10; ++k) {
    for (int i = 0; i < 2; ++i) {
      ASSERT_EQ(g.cell_of(gs, i), p.cell_of(ps, i));
      EXPECT_EQ((g.observe<2, 48>(gs, i)), (p.observe<2, 48>(ps, i)));
    }
    const std::vector<Action> a = independent_actions(g, gs, rng);
    g.step(gs, a, gr);
    p.step(ps, a, pr);
  }
}

TEST(PhysicsCoverageWorld, DiscHidesTheCornersOfTheWindow) {
  core::Scenario s = testing::paper_scenario();
  s.sensing.shape = core::SensingShape::Disc;
  s.sensing.memory = core::SensingMemory::None;
  const PhysicsCoverageWorld w(s, config(1));
  PhysicsCoverageState st;
  w.reset(st);
  const std::vector<CellType> win = window_of(w, st, 0);
  for (int dr = -2; dr <= 2; ++dr) {
    for (int dc = -2; dc <= 2; ++dc) {
      if (dc == 0 && dr == 0) continue;
      const CellType t = win[key_index(dc, dr, 2)];
      if (dc * dc + dr * dr > 4) {
        EXPECT_EQ(t, CellType::Unknown) << dc << "," << dr;
      } else {
        EXPECT_NE(t, CellType::Unknown) << dc << "," << dr;
      }
    }
  }
  // Robot 1 starts at (5, 6): (4, 6) is free and uncovered, (5, 4) the obstacle above.
  EXPECT_EQ(win[key_index(-1, 0, 2)], CellType::Uncovered);
  EXPECT_EQ(win[key_index(0, -2, 2)], CellType::Obstacle);
}

TEST(PhysicsCoverageWorld, OcclusionHidesCellsBehindWallsUntilAnotherRobotSeesThem) {
  // Robot 1 at (2, 1) has the wall column 3 on its right; (4, 1) lies behind it. Robot 2 starts
  // at (7, 2), too far to see (4, 1), and sees it after one move left.
  const std::string map =
      "#########\n"
      "#.1#....#\n"
      "#..#...2#\n"
      "#########\n";
  const int behind = key_index(2, 0, 2);  // (4, 1) from (2, 1)
  const int wall = key_index(1, 0, 2);    // (3, 1)
  for (const char* memory : {"shared", "none"}) {
    const core::Scenario s = testing::map_scenario(
        map, std::string("[sensing]\nocclusion = true\nmemory = \"") + memory + "\"\n");
    const PhysicsCoverageWorld w(s, config(2));
    PhysicsCoverageState st;
    w.reset(st);
    std::vector<CellType> win = window_of(w, st, 0);
    EXPECT_EQ(win[behind], CellType::Unknown) << memory;
    EXPECT_EQ(win[wall], CellType::Obstacle) << memory;                  // the wall's face is seen
    EXPECT_EQ(win[key_index(-1, 1, 2)], CellType::Uncovered) << memory;  // (1, 2), in the open
    std::array<double, 2> r{};
    w.step(st, std::array{kU, kL}, r);  // robot 1 bumps the top wall and stays
    ASSERT_EQ(w.cell_of(st, 0), (core::Cell{2, 1}));
    ASSERT_EQ(w.cell_of(st, 1), (core::Cell{6, 2}));
    win = window_of(w, st, 0);
    if (std::string(memory) == "shared") {
      EXPECT_EQ(win[behind], CellType::Uncovered);
    } else {
      EXPECT_EQ(win[behind], CellType::Unknown);
    }
    // Robot 2 itself sees (4, 1): offset (-2, -1) from (6, 2).
    EXPECT_EQ(window_of(w, st, 1)[key_index(-2, -1, 2)], CellType::Uncovered);
  }
}

TEST(PhysicsCoverageWorld, OcclusionMatchesSquareInAnOpenRoom) {
  // Nothing to hide in the paper field's open middle except what walls and obstacles cover: the
  // robot's four neighbours are always visible.
  core::Scenario s = testing::paper_scenario();
  s.sensing.occlusion = true;
  const PhysicsCoverageWorld w(s);
  PhysicsCoverageState st;
  w.reset(st);
  const std::vector<CellType> win = window_of(w, st, 0);
  for (auto [dc, dr] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
    EXPECT_NE(win[key_index(dc, dr, 2)], CellType::Unknown);
  }
}

TEST(PhysicsCoverageWorld, MetricFieldWithGivenStartCells) {
  // An 8 x 4 m rectangle: all 32 cells fit a 0.3 m disc, so all are free targets.
  const core::Scenario s = core::load_scenario_string(
      "name = \"box\"\n[field]\nboundary = [[0, 0], [8, 0], [8, 4], [0, 4]]\n", "box.toml");
  PhysicsCoverageConfig c = config(2);
  c.starts = {{0, 0}, {7, 3}};
  const PhysicsCoverageWorld w(s, c);
  EXPECT_EQ(w.map().cols, 8);
  EXPECT_EQ(w.map().rows, 4);
  EXPECT_EQ(w.target_cells(), 32);
  PhysicsCoverageState st;
  w.reset(st);
  EXPECT_EQ(w.covered(st), 2);
  std::array<double, 2> r{};
  w.step(st, std::array{kR, kL}, r);
  EXPECT_EQ(w.cell_of(st, 0), (core::Cell{1, 0}));
  EXPECT_EQ(w.cell_of(st, 1), (core::Cell{6, 3}));
  EXPECT_EQ(r[0], 10.0);
  EXPECT_EQ(r[1], 10.0);
  // Up from the top row: into the boundary, refused.
  w.step(st, std::array{kU, kD}, r);
  EXPECT_EQ(w.cell_of(st, 0), (core::Cell{1, 0}));
  EXPECT_EQ(w.cell_of(st, 1), (core::Cell{6, 3}));
  EXPECT_EQ(r[0], -1.0);
  EXPECT_EQ(st.metrics.failed_primitives, 2);
}

TEST(PhysicsCoverageWorld, BadStartCellsAreInputErrors) {
  const core::Scenario s = testing::paper_scenario();
  PhysicsCoverageConfig c = config(2);
  c.starts = {{5, 6}, {0, 0}};  // (0, 0) is the wall
  EXPECT_THROW(PhysicsCoverageWorld(s, c), core::InputError);
  c.starts = {{5, 6}, {5, 6}};
  EXPECT_THROW(PhysicsCoverageWorld(s, c), core::InputError);
  c.starts = {{5, 6}};
  EXPECT_THROW(PhysicsCoverageWorld(s, c), core::InputError);
}

// Everything an episode's outcome depends on, hashed.
std::uint64_t hash_episode(const PhysicsCoverageWorld& w, std::uint64_t seed, int steps,
                           PhysicsCoverageState& st) {
  w.reset(st);
  core::Rng rng(seed, "exploration");
  std::vector<Action> a(static_cast<std::size_t>(w.robots()));
  std::vector<double> r(a.size());
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (int k = 0; k < steps && !w.is_done(st); ++k) {
    for (auto& x : a) x = static_cast<Action>(rng.below(4));
    w.step(st, a, r);
    for (double x : r) h = fnv_of(h, x);
    for (int i = 0; i < w.robots(); ++i) {
      h = fnv_of(h, st.physics->position(i).x());
      h = fnv_of(h, st.physics->position(i).y());
      h = fnv_of(h, w.observe<1>(st, i).w[0]);
    }
  }
  h = fnv_of(h, st.metrics.sim_time_s);
  h = fnv_of(h, st.metrics.energy_j);
  h = fnv_of(h, st.metrics.collisions);
  h = fnv_of(h, st.metrics.failed_primitives);
  return h;
}

// Golden hash of a reference episode: 60 random joint steps of 3 robots on the paper field.
// Pinned from a Release build of this file (-ffp-contract=off); to update after a deliberate
// change of the physics or the rules, run the test and copy the value it prints.
constexpr std::uint64_t kGoldenEpisodeHash = 4354383226374263115ull;

TEST(PhysicsCoverageWorld, DeterministicAndGolden) {
  const PhysicsCoverageWorld w(testing::paper_scenario());
  PhysicsCoverageState a, b;
  const std::uint64_t h1 = hash_episode(w, 42, 60, a);
  const std::uint64_t h2 = hash_episode(w, 42, 60, b);
  EXPECT_EQ(h1, h2);
  EXPECT_EQ(a.physics->state(), b.physics->state());
  // A second episode in the same state object gives the same again (reset rebuilds the world).
  EXPECT_EQ(hash_episode(w, 42, 60, a), h1);
  EXPECT_EQ(h1, kGoldenEpisodeHash) << "golden hash now " << h1;
}

// Everything an episode at size depends on, hashed: rewards, poses, every robot's whole window,
// the swept cells, and at the end the visit counts, first robots and metrics.
std::uint64_t hash_large_episode(const PhysicsCoverageWorld& w, int steps) {
  PhysicsCoverageState st;
  w.reset(st);
  core::Rng rng(9, "exploration");
  std::vector<Action> a(static_cast<std::size_t>(w.robots()));
  std::vector<double> r(a.size());
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (int k = 0; k < steps && !w.is_done(st); ++k) {
    for (auto& x : a) x = static_cast<Action>(rng.below(4));
    w.step(st, a, r);
    for (double x : r) h = fnv_of(h, x);
    for (int i = 0; i < w.robots(); ++i) {
      h = fnv_of(h, st.physics->position(i).x());
      h = fnv_of(h, st.physics->position(i).y());
      h = fnv_of(h, st.physics->velocity(i).x());
      const std::vector<CellType> win = window_of(w, st, i);
      h = fnv(h, win.data(), win.size() * sizeof(CellType));
      for (const core::Cell& c : st.last.robots[i].swept) h = fnv_of(h, c);
      h = fnv_of(h, st.last.robots[i].end_error_m);
    }
  }
  h = fnv(h, st.visits.data(), st.visits.size() * sizeof(st.visits[0]));
  // One byte per cell, as when first_robot was a byte array (the pinned hashes; these episodes
  // have fewer than 255 robots, so every owner fits).
  const std::vector<std::uint8_t> owner_bytes(st.first_robot.begin(), st.first_robot.end());
  h = fnv(h, owner_bytes.data(), owner_bytes.size());
  h = fnv(h, st.known.data(), st.known.size());
  h = fnv_of(h, st.metrics.sim_time_s);
  h = fnv_of(h, st.metrics.energy_j);
  h = fnv_of(h, st.metrics.collisions);
  h = fnv_of(h, st.metrics.failed_primitives);
  h = fnv_of(h, st.physics->steps());
  return h;
}

// A 40 x 40 cell map, 10% random obstacles, 48 robots placed at random.
core::Scenario large_map(const std::string& sensing) {
  return core::load_scenario_string(
      "name = \"large\"\nseed = 3\n[field]\n[field.random]\ncols = 40\nrows = 40\n"
      "obstacles = 144\nmargin = 1\n[robots]\ncount = 48\nplacement = \"random\"\n"
      "[sensing]\nradius = 2\n" +
          sensing,
      "large.toml");
}

// Golden hashes of episodes with many robots (the physics world at size must give these
// results bit for bit whatever it does to be fast). Pinned from a Release build
// (-ffp-contract=off); after a deliberate change of the physics or the rules, run the test and
// copy the values it prints.
constexpr std::uint64_t kGoldenLargeSquare = 17219428459616356349ull;
constexpr std::uint64_t kGoldenLargeOcclusion = 3714218372781527019ull;
constexpr std::uint64_t kGoldenOpenField = 2319858399042350414ull;

TEST(PhysicsCoverageWorld, GoldenEpisodesWithManyRobots) {
  const PhysicsCoverageWorld square(large_map("memory = \"none\"\n"));
  ASSERT_EQ(square.robots(), 48);
  const std::uint64_t h_square = hash_large_episode(square, 12);
  EXPECT_EQ(hash_large_episode(square, 12), h_square);
  EXPECT_EQ(h_square, kGoldenLargeSquare) << "golden hash now " << h_square;

  const PhysicsCoverageWorld occluded(
      large_map("shape = \"disc\"\nocclusion = true\nmemory = \"shared\"\n"));
  const std::uint64_t h_occluded = hash_large_episode(occluded, 12);
  EXPECT_NE(h_occluded, h_square);
  EXPECT_EQ(h_occluded, kGoldenLargeOcclusion) << "golden hash now " << h_occluded;

  // An open 48 x 48 m metric field (a chain boundary) with 36 robots 8 cells apart.
  const core::Scenario open = core::load_scenario_string(
      "name = \"open\"\n[field]\nboundary = [[0, 0], [48, 0], [48, 48], [0, 48]]\n", "open.toml");
  PhysicsCoverageConfig c = config(36);
  for (int r = 0; r < 6; ++r) {
    for (int k = 0; k < 6; ++k) c.starts.push_back({4 + 8 * k, 4 + 8 * r});
  }
  const PhysicsCoverageWorld field(open, c);
  const std::uint64_t h_open = hash_large_episode(field, 12);
  EXPECT_EQ(h_open, kGoldenOpenField) << "golden hash now " << h_open;
}

}  // namespace
}  // namespace fieldcov::env
