// [noise] in the grid world (env/grid_world.h, docs/scenario-format.md): sensing misreads of the
// window (the truth still decides moves and coverage), slip, velocity noise without effect,
// localisation refused; each kind on its own stream; the same seed the same run; the streams
// seeded by the state's reset count (what a resumed training run continues).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/rng.h"
#include "core/scenario.h"
#include "discretizer/observation.h"
#include "env/grid_world.h"
#include "support/paper_field.h"

namespace fieldcov::env {
namespace {

using discretizer::CellType;

core::Scenario paper_with(const std::vector<std::string>& sets) {
  std::vector<core::Override> o;
  for (const std::string& set : sets) o.push_back(core::parse_override(set));
  return core::load_scenario(testing::paper_scenario().source, o);
}

// A room with one pillar, two robots, radius 1.
constexpr const char* kRoom =
    "#######\n"
    "#1....#\n"
    "#..#..#\n"
    "#....2#\n"
    "#######\n";

core::Scenario room(const std::string& noise) {
  return testing::map_scenario(
      kRoom, "[robots]\ncount = 2\n[sensing]\nradius = 1\n[noise.sensing]\n" + noise);
}

// The same fixed actions for every run of a test.
std::vector<std::vector<Action>> actions(int robots, int steps, int count = 4) {
  core::Rng rng(3, "test");
  std::vector<std::vector<Action>> out(static_cast<std::size_t>(steps));
  for (auto& step : out) {
    for (int i = 0; i < robots; ++i) step.push_back(static_cast<Action>(rng.below(count)));
  }
  return out;
}

TEST(GridNoise, OffOrVelocityOnlyKeepsThePaperFastPathAndItsResults) {
  const GridWorld plain(testing::paper_scenario());
  const GridWorld velocity(paper_with({"noise.actuation.velocity=0.2"}));
  const GridWorld zero(paper_with({"noise.actuation.slip=0", "noise.sensing.missed_obstacle=0"}));
  for (const GridWorld* w : {&plain, &velocity, &zero}) {
    EXPECT_FALSE(w->noisy());
    EXPECT_FALSE(w->slow_path());
  }
  GridState a, b;
  plain.reset(a);
  velocity.reset(b);
  std::vector<double> ra(3), rb(3);
  for (const auto& act : actions(3, 300)) {
    plain.step(a, act, ra);
    velocity.step(b, act, rb);
    ASSERT_EQ(a, b);
    ASSERT_EQ(ra, rb);
  }
}

TEST(GridNoise, LocalisationIsRefusedNamingTheKey) {
  try {
    const GridWorld w(paper_with({"noise.localisation.drift=0.1"}));
    ADD_FAILURE() << "localisation noise was accepted by the grid world";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("noise.localisation.drift"), std::string::npos) << what;
    EXPECT_NE(what.find("physics"), std::string::npos) << what;
    EXPECT_NE(what.find("paper-12x12.toml"), std::string::npos) << what;
  }
  // A correction rate without drift is no noise: accepted.
  EXPECT_NO_THROW(GridWorld(paper_with({"noise.localisation.correction_rate=2"})));
}

TEST(GridNoise, SensingMisreadsTheWindowWhileTheTruthDecidesMoves) {
  // Robot 1 at (1, 1): its window holds walls above and left, free cells right and below.
  auto window = [](const GridWorld& w, const GridState& s) {
    return discretizer::decode(w.observe<1>(s, 0), 1);
  };
  const GridWorld truth(room(""));
  GridState t;
  truth.reset(t);
  const std::vector<CellType> real = window(truth, t);
  ASSERT_EQ(real[0], CellType::Obstacle);
  ASSERT_EQ(real[5], CellType::Uncovered);  // right of the robot (decode: full window)
  {
    // Every wall reads free, but the robot still cannot walk into it.
    const GridWorld w(room("missed_obstacle = 1.0\n"));
    EXPECT_TRUE(w.noisy());
    GridState s;
    w.reset(s);
    const std::vector<CellType> seen = window(w, s);
    for (std::size_t k = 0; k < seen.size(); ++k) {
      EXPECT_EQ(seen[k], real[k] == CellType::Obstacle ? CellType::Uncovered : real[k]) << k;
    }
    std::vector<double> r(2);
    w.step(s, std::vector<Action>{Action::Up, Action::Left}, r);
    EXPECT_EQ(w.cell_of(s, 0), (core::Cell{1, 1}));
    EXPECT_LT(r[0], 0.0);  // stayed on its covered start cell
  }
  {
    // Every free cell reads as an obstacle, but the robot walks on.
    const GridWorld w(room("phantom_obstacle = 1.0\n"));
    GridState s;
    w.reset(s);
    const std::vector<CellType> seen = window(w, s);
    for (std::size_t k = 0; k < seen.size(); ++k) {
      const bool free = real[k] == CellType::Uncovered || real[k] == CellType::Covered;
      EXPECT_EQ(seen[k], free ? CellType::Obstacle : real[k]) << k;
    }
    std::vector<double> r(2);
    w.step(s, std::vector<Action>{Action::Right, Action::Left}, r);
    EXPECT_EQ(w.cell_of(s, 0), (core::Cell{2, 1}));
    EXPECT_EQ(r[0], 10.0);
  }
  {
    // Covered cells read uncovered: the start cell left behind looks new, yet is scored covered.
    const GridWorld w(room("stale_coverage = 1.0\n"));
    GridState s;
    w.reset(s);
    std::vector<double> r(2);
    w.step(s, std::vector<Action>{Action::Right, Action::Left}, r);
    EXPECT_EQ(window(w, s)[3], CellType::Uncovered);  // left of the robot: its start cell
    w.step(s, std::vector<Action>{Action::Left, Action::Left}, r);
    EXPECT_LT(r[0], 0.0);
  }
}

TEST(GridNoise, TheSameSeedGivesTheSameRunAnotherSeedAnother) {
  const std::vector<std::string> noise = {"noise.sensing.missed_obstacle=0.1",
                                          "noise.sensing.stale_coverage=0.2",
                                          "noise.actuation.slip=0.2"};
  std::vector<std::string> other = noise;
  other.push_back("seed=99");
  const GridWorld a(paper_with(noise)), b(paper_with(noise)), c(paper_with(other));
  GridState sa, sb, sc;
  a.reset(sa);
  b.reset(sb);
  c.reset(sc);
  std::vector<double> r(3);
  bool differ = false;
  for (const auto& act : actions(3, 200)) {
    a.step(sa, act, r);
    b.step(sb, act, r);
    c.step(sc, act, r);
    ASSERT_EQ(sa, sb);
    for (int i = 0; i < 3; ++i) ASSERT_EQ(a.observe<1>(sa, i), b.observe<1>(sb, i));
    differ = differ || sa.misread != sc.misread || sa.pos != sc.pos;
  }
  EXPECT_TRUE(differ);
}

TEST(GridNoise, EachKindDrawsFromItsOwnStream) {
  const std::string sensing = "noise.sensing.phantom_obstacle=0.1";
  const std::string slip = "noise.actuation.slip=0.3";
  const GridWorld only_sensing(paper_with({sensing})), only_slip(paper_with({slip}));
  const GridWorld both(paper_with({sensing, slip}));
  GridState s1, s2, s3;
  only_sensing.reset(s1);
  only_slip.reset(s2);
  both.reset(s3);
  ASSERT_FALSE(s1.misread.empty());
  std::vector<double> r1(3), r2(3), r3(3);
  int slipped = 0;
  for (const auto& act : actions(3, 300)) {
    // The sensing draws do not depend on slip, the moves not on sensing.
    ASSERT_EQ(s1.misread, s3.misread);
    only_sensing.step(s1, act, r1);
    only_slip.step(s2, act, r2);
    both.step(s3, act, r3);
    ASSERT_EQ(s2.pos, s3.pos);
    ASSERT_EQ(s2.visits, s3.visits);
    ASSERT_EQ(r2, r3);
    slipped += s1.pos != s3.pos;
  }
  EXPECT_GT(slipped, 0);  // slip did change the moves
}

TEST(GridNoise, SlipStopsThatShareOfMovesAsIdleSteps) {
  const GridWorld w(paper_with({"noise.actuation.slip=0.3", "metrics.detail=true"}));
  GridState s;
  w.reset(s);
  std::vector<double> r(3);
  const int steps = 3000;
  for (const auto& act : actions(3, steps)) w.step(s, act, r);
  std::int64_t idle = 0;
  for (const std::int64_t k : s.study.idle) idle += k;
  const MoveFailures& f = s.study.failures;
  const double share = static_cast<double>(idle - f.blocked - f.robot - f.corner) / (3.0 * steps);
  EXPECT_NEAR(share, 0.3, 0.03);
}

TEST(GridNoise, TheStreamsFollowTheResetCount) {
  // A state that starts at reset count 4 (as a resumed training run's) draws episode 5's noise.
  const GridWorld w(paper_with({"noise.sensing.missed_obstacle=0.1", "noise.actuation.slip=0.2"}));
  GridState run, resumed, first;
  for (int k = 0; k < 5; ++k) w.reset(run);
  resumed.resets = 4;
  w.reset(resumed);
  w.reset(first);
  EXPECT_EQ(run, resumed);
  EXPECT_NE(run.misread, first.misread);
  std::vector<double> r(3);
  for (const auto& act : actions(3, 100)) {
    w.step(run, act, r);
    w.step(resumed, act, r);
  }
  EXPECT_EQ(run, resumed);
}

}  // namespace
}  // namespace fieldcov::env
