#include "physics/world.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <box2d/box2d.h>

#include "physics/controller.h"

// Box2D 2.4.1 fills b2World::GetProfile() by timing every island of every step with
// gettimeofday: seven clock reads per awake body per step (b2Island::Solve), which on the
// development VM (kvm-clock) cost about 45% of a step with many robots (perf). These definitions
// replace libbox2d's b2Timer: the library calls its timer through its PLT, so the dynamic linker
// binds those calls to the definitions linked into the program. The timer reads no clock and
// reports 0 ms, so GetProfile() is all zeros; nothing Box2D simulates depends on it (results are
// bit for bit the same). The physics world times b2World::Step itself
// (step_seconds_this_thread()).
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }

namespace fieldcov::physics {

namespace {

b2Vec2 to_b2(const core::Point& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}
core::Point from_b2(const b2Vec2& v) { return {v.x, v.y}; }

// Fixture user data: 0 for the field, 1 + index for a robot.
std::uintptr_t robot_tag(b2Fixture* f) { return f->GetUserData().pointer; }

class ContactCounter : public b2ContactListener {
 public:
  void BeginContact(b2Contact* contact) override {
    const bool a = robot_tag(contact->GetFixtureA()) != 0;
    const bool b = robot_tag(contact->GetFixtureB()) != 0;
    if (a && b) {
      ++robot_robot;
    } else if (a || b) {
      ++robot_static;
    }
  }
  std::int64_t robot_robot = 0;
  std::int64_t robot_static = 0;
};

class FirstStaticHit : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float) override {
    if (robot_tag(fixture) != 0) return -1.0f;  // robots do not block
    hit = true;
    return 0.0f;  // stop at the first static hit
  }
  bool hit = false;
};

enum class Phase : std::uint8_t { Drive, Return, Done };

// The running primitive of one robot.
struct Primitive {
  Phase phase = Phase::Done;
  core::Point goal{0.0, 0.0};  // metres: the current phase's target point
  bool hold = false;           // when Done: keep holding `goal` (else brake to rest)
  std::int64_t deadline = 0;   // physics step at which the phase times out
  double best = 0.0;           // closest distance to goal so far in this phase, metres
  std::int64_t best_step = 0;  // physics step when best last improved by stall_progress
  PrimitiveOutcome out;
};

}  // namespace

namespace {
// Wall time inside b2World::Step on this thread, measured around each call (Box2D's own profile
// is switched off, see b2Timer above).
thread_local double t_step_seconds = 0.0;
}  // namespace

double step_seconds_this_thread() { return t_step_seconds; }

struct PhysicsWorld::Impl {
  // Fixed spec.
  WorldConfig config;
  discretizer::GridFrame frame;
  discretizer::GridMap raster;
  StaticGeometry geometry;
  ApproachLaw law;
  double radius = 0.3;
  double dt = 1.0 / 60.0;
  int velocity_iterations = 8;
  int position_iterations = 3;

  // Mutable state.
  b2World world{b2Vec2(0.0f, 0.0f)};
  ContactCounter contacts;
  std::vector<b2Body*> bodies;
  std::int64_t steps = 0;
  double energy_j = 0.0;
  std::vector<Primitive> primitives;
  std::int64_t step_begin = 0;
  double step_energy_begin = 0.0;
  std::int64_t rr_begin = 0;
  std::int64_t rs_begin = 0;

  core::Point position(int r) const { return from_b2(bodies[r]->GetPosition()); }
  core::Point velocity(int r) const { return from_b2(bodies[r]->GetLinearVelocity()); }

  std::int64_t phase_deadline(double distance) const {
    const double seconds =
        config.timeout_factor * std::max(distance, frame.cell_size) / law.max_speed +
        config.timeout_margin;
    return steps + static_cast<std::int64_t>(std::ceil(seconds / dt));
  }

  void start_phase(Primitive& p, Phase phase, const core::Point& goal, const core::Point& at) {
    p.phase = phase;
    p.goal = goal;
    p.best = (goal - at).norm();
    p.best_step = steps;
    p.deadline = phase_deadline(p.best);
  }

  void record_cell(Primitive& p, core::Cell c) {
    // Most physics steps end in the cell entered last: no search then.
    if (!p.out.swept.empty() && p.out.swept.back() == c) return;
    if (std::find(p.out.swept.begin(), p.out.swept.end(), c) == p.out.swept.end()) {
      p.out.swept.push_back(c);
    }
  }

  // The phase failed (stall or time-out): drive back, or give up when already driving back.
  void fail_phase(Primitive& p, const core::Point& at) {
    if (p.phase == Phase::Drive) {
      // Back to the cell the robot is in as far as the grid goes: the one it set out from (like
      // a refused move in the grid world). Two robots that meet halfway then part again.
      start_phase(p, Phase::Return, frame.centre(p.out.start), at);
    } else {
      p.phase = Phase::Done;
      p.hold = false;
    }
  }
};

PhysicsWorld::PhysicsWorld(const core::Scenario& scenario, const std::vector<core::Cell>& starts,
                           WorldConfig config)
    : m_impl(std::make_unique<Impl>()) {
  Impl& w = *m_impl;
  w.config = config;
  w.frame = discretizer::grid_frame(scenario.field);
  w.raster = discretizer::rasterize(scenario);
  w.geometry = build_static_geometry(scenario.field, config.geometry);
  w.law = {scenario.robots.max_speed, scenario.robots.max_accel, config.brake_fraction,
           config.approach_gain};
  w.radius = scenario.robots.radius;
  w.dt = scenario.physics.dt;
  w.velocity_iterations = scenario.physics.velocity_iterations;
  w.position_iterations = scenario.physics.position_iterations;
  w.world.SetContactListener(&w.contacts);
  w.world.SetAllowSleeping(false);

  b2BodyDef ground_def;
  b2Body* ground = w.world.CreateBody(&ground_def);
  for (const Box& box : w.geometry.boxes) {
    b2PolygonShape shape;
    const core::Point half = 0.5 * (box.hi - box.lo);
    shape.SetAsBox(static_cast<float>(half.x()), static_cast<float>(half.y()),
                   to_b2(0.5 * (box.lo + box.hi)), 0.0f);
    ground->CreateFixture(&shape, 0.0f);
  }
  for (const Loop& loop : w.geometry.loops) {
    std::vector<b2Vec2> vertices;
    for (const core::Point& p : loop.vertices) vertices.push_back(to_b2(p));
    b2ChainShape shape;
    shape.CreateLoop(vertices.data(), static_cast<int32>(vertices.size()));
    ground->CreateFixture(&shape, 0.0f);
  }

  for (std::size_t i = 0; i < starts.size(); ++i) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = to_b2(w.frame.centre(starts[i]));
    def.fixedRotation = true;
    def.allowSleep = false;
    b2Body* body = w.world.CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(w.radius);
    b2FixtureDef fixture;
    fixture.shape = &circle;
    fixture.density = static_cast<float>(config.density);
    fixture.friction = static_cast<float>(config.friction);
    fixture.restitution = static_cast<float>(config.restitution);
    fixture.userData.pointer = i + 1;
    body->CreateFixture(&fixture);
    w.bodies.push_back(body);
  }
  w.primitives.resize(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    w.primitives[i].goal = w.frame.centre(starts[i]);
    w.primitives[i].hold = true;
  }
}

PhysicsWorld::~PhysicsWorld() = default;
PhysicsWorld::PhysicsWorld(PhysicsWorld&&) noexcept = default;
PhysicsWorld& PhysicsWorld::operator=(PhysicsWorld&&) noexcept = default;

int PhysicsWorld::robots() const { return static_cast<int>(m_impl->bodies.size()); }
const WorldConfig& PhysicsWorld::config() const { return m_impl->config; }
const discretizer::GridFrame& PhysicsWorld::frame() const { return m_impl->frame; }
const discretizer::GridMap& PhysicsWorld::raster() const { return m_impl->raster; }
const StaticGeometry& PhysicsWorld::geometry() const { return m_impl->geometry; }
double PhysicsWorld::radius() const { return m_impl->radius; }
double PhysicsWorld::dt() const { return m_impl->dt; }
core::Point PhysicsWorld::position(int robot) const { return m_impl->position(robot); }
core::Point PhysicsWorld::velocity(int robot) const { return m_impl->velocity(robot); }
core::Cell PhysicsWorld::cell_of(int robot) const {
  return m_impl->frame.cell_at(m_impl->position(robot));
}
std::int64_t PhysicsWorld::steps() const { return m_impl->steps; }
double PhysicsWorld::time() const { return static_cast<double>(m_impl->steps) * m_impl->dt; }

PhysicsState PhysicsWorld::state() const {
  const Impl& w = *m_impl;
  PhysicsState s;
  for (int r = 0; r < robots(); ++r) s.robots.push_back({w.position(r), w.velocity(r)});
  s.steps = w.steps;
  s.energy_j = w.energy_j;
  s.robot_robot_contacts = w.contacts.robot_robot;
  s.robot_static_contacts = w.contacts.robot_static;
  return s;
}

void PhysicsWorld::place(int robot, const core::Point& p) {
  Impl& w = *m_impl;
  FIELDCOV_ASSERT(robot >= 0 && robot < robots());
  FIELDCOV_ASSERT(w.primitives[robot].phase == Phase::Done);
  w.bodies[robot]->SetTransform(to_b2(p), 0.0f);
  w.bodies[robot]->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  w.primitives[robot].goal = p;
  w.primitives[robot].hold = true;
}

void PhysicsWorld::begin_step(std::span<const Move> moves) {
  Impl& w = *m_impl;
  FIELDCOV_ASSERT(static_cast<int>(moves.size()) == robots());
  w.step_begin = w.steps;
  w.step_energy_begin = w.energy_j;
  w.rr_begin = w.contacts.robot_robot;
  w.rs_begin = w.contacts.robot_static;
  for (int r = 0; r < robots(); ++r) {
    Primitive& p = w.primitives[r];
    FIELDCOV_ASSERT(p.phase == Phase::Done);
    const core::Point at = w.position(r);
    p.out = {};
    p.out.start = w.frame.cell_at(at);
    p.out.target = {p.out.start.col + moves[r].dcol, p.out.start.row + moves[r].drow};
    p.hold = true;
    w.record_cell(p, p.out.start);
    w.start_phase(p, Phase::Drive, w.frame.centre(p.out.target), at);
  }
}

bool PhysicsWorld::advance() {
  Impl& w = *m_impl;
  const int n = robots();
  // Act: one force per robot from its velocity controller.
  for (int r = 0; r < n; ++r) {
    Primitive& p = w.primitives[r];
    b2Body* body = w.bodies[r];
    const core::Point at = w.position(r);
    const core::Point v = w.velocity(r);
    const core::Point v_des = p.phase != Phase::Done || p.hold
                                  ? approach_velocity(p.goal - at, w.law)
                                  : core::Point(core::Point::Zero());
    const core::Point force = actuator_force(body->GetMass(), v, v_des, w.dt, w.law.max_accel);
    w.energy_j += std::abs(force.dot(v)) * w.dt;
    body->ApplyForceToCenter(to_b2(force), true);
  }
  const auto t0 = std::chrono::steady_clock::now();
  w.world.Step(static_cast<float>(w.dt), w.velocity_iterations, w.position_iterations);
  t_step_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++w.steps;

  // Sense: speed governor, swept cells, arrival, stall and time-out.
  const double tolerance = w.config.arrive_tolerance * w.frame.cell_size;
  const double slow = w.config.arrive_speed * w.law.max_speed;
  const double progress = w.config.stall_progress * w.frame.cell_size;
  const auto window = static_cast<std::int64_t>(std::ceil(w.config.stall_window / w.dt));
  bool running = false;
  for (int r = 0; r < n; ++r) {
    b2Body* body = w.bodies[r];
    const b2Vec2 vb = body->GetLinearVelocity();
    const float speed = vb.Length();
    if (speed > static_cast<float>(w.law.max_speed)) {
      body->SetLinearVelocity(static_cast<float>(w.law.max_speed) / speed * vb);
    }
    Primitive& p = w.primitives[r];
    if (p.phase == Phase::Done) continue;
    const core::Point at = w.position(r);
    w.record_cell(p, w.frame.cell_at(at));
    const double d = (p.goal - at).norm();
    if (d < tolerance && w.velocity(r).norm() < slow) {
      if (p.phase == Phase::Drive) p.out.arrived = true;
      p.phase = Phase::Done;
      p.hold = true;
      continue;
    }
    if (d < p.best - progress) {
      p.best = d;
      p.best_step = w.steps;
    }
    if (w.steps >= p.deadline) {
      p.out.timed_out = true;
      w.fail_phase(p, at);
    } else if (w.steps - p.best_step >= window && d > 2.0 * tolerance) {
      p.out.stalled = true;
      w.fail_phase(p, at);
    }
    running = running || p.phase != Phase::Done;
  }
  return running;
}

StepReport PhysicsWorld::end_step() {
  Impl& w = *m_impl;
  StepReport report;
  for (int r = 0; r < robots(); ++r) {
    Primitive& p = w.primitives[r];
    FIELDCOV_ASSERT(p.phase == Phase::Done);
    const core::Point at = w.position(r);
    p.out.end = w.frame.cell_at(at);
    p.out.end_error_m = (p.goal - at).norm();
    report.robots.push_back(p.out);
  }
  report.robot_robot_contacts = static_cast<int>(w.contacts.robot_robot - w.rr_begin);
  report.robot_static_contacts = static_cast<int>(w.contacts.robot_static - w.rs_begin);
  report.energy_j = w.energy_j - w.step_energy_begin;
  report.physics_steps = w.steps - w.step_begin;
  report.sim_time_s = static_cast<double>(report.physics_steps) * w.dt;
  return report;
}

StepReport PhysicsWorld::joint_step(std::span<const Move> moves) {
  begin_step(moves);
  while (advance()) {
  }
  return end_step();
}

bool PhysicsWorld::segment_blocked(const core::Point& a, const core::Point& b) const {
  if (a == b) {
    // Box2D cannot cast a zero-length ray; test the point with a tiny one instead.
    return segment_blocked(a, a + core::Point(1e-6, 0.0));
  }
  FirstStaticHit callback;
  m_impl->world.RayCast(&callback, to_b2(a), to_b2(b));
  return callback.hit;
}

}  // namespace fieldcov::physics
