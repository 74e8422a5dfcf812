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
  bool turning = false;        // differential: turning in place towards goal
  double best_turn = 0.0;      // differential: smallest bearing error of this turn, radians
  PrimitiveOutcome out;
};

// A differential robot's wheels and heading (the heading is ours: the Box2D body keeps a fixed
// rotation, which a disc's contacts never need).
struct Wheels {
  double heading = 0.0;  // radians from +x
  double left = 0.0;     // m/s, the wheel speeds commanded last
  double right = 0.0;
  double omega = 0.0;  // rad/s actually turned last step
};

constexpr double kPi = 3.141592653589793;

// Angle in (-pi, pi].
double wrap_angle(double a) {
  while (a > kPi) a -= 2.0 * kPi;
  while (a <= -kPi) a += 2.0 * kPi;
  return a;
}

// Bearing error of a robot at heading `heading` towards `to_goal`, radians in (-pi, pi].
double bearing_error(const core::Point& to_goal, double heading) {
  return wrap_angle(std::atan2(to_goal.y(), to_goal.x()) - heading);
}

// The error of the robot's nearer end (its front, or its back when the goal lies behind it: the
// robot then drives backwards), radians in [-pi/2, pi/2]. For a in (-pi, pi], |a| <= pi/2 (the
// double nearest pi/2, just below it) decides exactly as cos(a) >= 0 did, without the cosine
// (a differential robot's step computes this twice per robot: a tenth of its cost).
double end_error(double a) { return std::abs(a) <= 0.5 * kPi ? a : wrap_angle(a - kPi); }

}  // namespace

std::uint64_t noise_seed(std::uint64_t seed, std::uint64_t episode) {
  return core::mix64(seed ^ core::mix64(episode + 0x6e6f697365ull));  // "noise"
}

double Gaussian::operator()(core::Rng& rng) {
  if (m_has_spare) {
    m_has_spare = false;
    return m_spare;
  }
  const double u1 = 1.0 - rng.uniform();  // (0, 1]
  const double u2 = rng.uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  m_spare = r * std::sin(2.0 * kPi * u2);
  m_has_spare = true;
  return r * std::cos(2.0 * kPi * u2);
}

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
  double radius = 0.3;  // the largest robot's
  // Per robot: body and drive, and its approach law (holonomic) or wheel law (differential).
  std::vector<core::RobotModel> models;
  std::vector<ApproachLaw> laws;
  bool any_differential = false;
  core::NoiseSpec noise;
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
  std::vector<Wheels> wheels;  // per robot (differential robots only use theirs)
  double turn_time_s = 0.0;
  double turn_energy_j = 0.0;
  double step_turn_time_begin = 0.0;
  double step_turn_energy_begin = 0.0;
  // Noise: own streams, and per robot the estimate's offset from the truth.
  core::Rng actuation_rng{0, "noise.actuation"};
  core::Rng localisation_rng{0, "noise.localisation"};
  Gaussian actuation_normal;
  Gaussian localisation_normal;
  std::vector<core::Point> offsets;
  std::vector<core::Point> before;  // per robot: position before the physics step

  core::Point position(int r) const { return from_b2(bodies[r]->GetPosition()); }
  core::Point velocity(int r) const { return from_b2(bodies[r]->GetLinearVelocity()); }
  // The robot's estimate of its position.
  core::Point estimate(int r) const {
    return noise.localisation.any() ? core::Point(position(r) + offsets[r]) : position(r);
  }
  bool differential(int r) const { return models[r].drive == core::Drive::Differential; }

  std::int64_t phase_deadline(int r, double distance, double turn) const {
    double seconds =
        config.timeout_factor * std::max(distance, frame.cell_size) / laws[r].max_speed +
        config.timeout_margin;
    if (differential(r)) {
      // Turning |turn| radians at the wheels' limits: accelerate, cruise, brake.
      const core::RobotModel& m = models[r];
      const double omega_max = 2.0 * m.max_wheel_speed / m.wheel_base;
      const double alpha_max = 2.0 * config.brake_fraction * m.max_wheel_accel / m.wheel_base;
      seconds += config.timeout_factor * (std::abs(turn) / omega_max + omega_max / alpha_max);
    }
    return steps + static_cast<std::int64_t>(std::ceil(seconds / dt));
  }

  void start_phase(Primitive& p, Phase phase, const core::Point& goal, const core::Point& at,
                   int r) {
    p.phase = phase;
    p.goal = goal;
    p.best = (goal - at).norm();
    p.best_step = steps;
    double turn = 0.0;
    if (differential(r)) {
      turn = end_error(bearing_error(goal - at, wheels[r].heading));
      p.turning = std::abs(turn) > kTurnDone && p.best > config.arrive_tolerance * frame.cell_size;
      p.best_turn = std::abs(turn);
      if (!p.turning) turn = 0.0;
    }
    p.deadline = phase_deadline(r, p.best, turn);
  }

  // Differential drive: the wheel speeds that take robot r towards its goal (or hold it), then
  // the wheels' limits; returns the body velocity along the heading and sets the turn rate.
  core::Point differential_velocity(int r, Primitive& p, const core::Point& at, bool act) {
    const core::RobotModel& m = models[r];
    Wheels& wh = wheels[r];
    double v_cmd = 0.0;
    double w_cmd = 0.0;
    const core::Point to_goal = p.goal - at;
    const double d = to_goal.norm();
    const double tolerance = config.arrive_tolerance * frame.cell_size;
    if (act && d > 0.0 && !(p.phase == Phase::Done && d < tolerance)) {
      const double a = bearing_error(to_goal, wh.heading);
      const double a_end = end_error(a);
      if (p.phase != Phase::Done) {
        if (p.turning && (std::abs(a_end) < kTurnDone || d < tolerance)) p.turning = false;
        if (!p.turning && std::abs(a_end) > kTurnAgain && d > kTurnNear * frame.cell_size) {
          p.turning = true;
          p.best_turn = std::abs(a_end);
          p.best_step = steps;
        }
      } else {
        p.turning = false;
      }
      const double omega_max = 2.0 * m.max_wheel_speed / m.wheel_base;
      const double alpha_max = 2.0 * config.brake_fraction * m.max_wheel_accel / m.wheel_base;
      if (p.turning) {
        // Turn in place with the approach law's profile in angle.
        const double e = std::abs(a_end);
        w_cmd = std::copysign(
            std::min({omega_max, std::sqrt(2.0 * alpha_max * e), config.approach_gain * e}), a_end);
      } else {
        const ApproachLaw& law = laws[r];
        const double speed = std::min(
            {law.max_speed, std::sqrt(2.0 * law.brake_fraction * law.max_accel * d), law.gain * d});
        const double c = std::cos(a);
        v_cmd = speed * c;
        // Steer the nearer end (front, or back when reversing) at the goal.
        w_cmd = std::clamp(config.approach_gain * a_end, -omega_max, omega_max);
      }
    }
    // Wheels: speed limit (keeping the ratio), then acceleration limit.
    double left = v_cmd - 0.5 * w_cmd * m.wheel_base;
    double right = v_cmd + 0.5 * w_cmd * m.wheel_base;
    const double top = std::max(std::abs(left), std::abs(right));
    if (top > m.max_wheel_speed) {
      left *= m.max_wheel_speed / top;
      right *= m.max_wheel_speed / top;
    }
    const double dv = m.max_wheel_accel * dt;
    wh.left += std::clamp(left - wh.left, -dv, dv);
    wh.right += std::clamp(right - wh.right, -dv, dv);
    double l = wh.left;
    double rr = wh.right;
    if (noise.actuation.velocity > 0.0) {
      l *= 1.0 + noise.actuation.velocity * actuation_normal(actuation_rng);
      rr *= 1.0 + noise.actuation.velocity * actuation_normal(actuation_rng);
    }
    const double v = std::clamp(0.5 * (l + rr), -m.max_speed, m.max_speed);
    wh.omega = (rr - l) / m.wheel_base;
    return v * core::Point(std::cos(wh.heading), std::sin(wh.heading));
  }

  // Localisation noise after a physics step: the estimate's offset takes a random-walk step
  // with variance drift^2 times the distance moved (per axis), a correction (probability
  // correction_rate dt) sets it to zero, and so does an estimate whose cell is not free.
  void drift(int r) {
    const core::Point at = position(r);
    const double moved = (at - before[r]).norm();
    const double sigma = noise.localisation.drift * std::sqrt(moved);
    const double nx = localisation_normal(localisation_rng);
    const double ny = localisation_normal(localisation_rng);
    offsets[r] += sigma * core::Point(nx, ny);
    if (noise.localisation.correction_rate > 0.0 &&
        localisation_rng.uniform() < noise.localisation.correction_rate * dt) {
      offsets[r] = core::Point::Zero();
    }
    const core::Cell c = frame.cell_at(at + offsets[r]);
    if (!frame.contains(c) || raster.at(c.col, c.row) != discretizer::CellClass::Free) {
      offsets[r] = core::Point::Zero();
    }
  }

  void record_cell(Primitive& p, core::Cell c) {
    // Most physics steps end in the cell entered last: no search then.
    if (!p.out.swept.empty() && p.out.swept.back() == c) return;
    if (std::find(p.out.swept.begin(), p.out.swept.end(), c) == p.out.swept.end()) {
      p.out.swept.push_back(c);
    }
  }

  // The phase failed (stall or time-out): drive back, or give up when already driving back.
  void fail_phase(Primitive& p, const core::Point& at, int r) {
    if (p.phase == Phase::Drive) {
      // Back to the cell the robot is in as far as the grid goes: the one it set out from (like
      // a refused move in the grid world). Two robots that meet halfway then part again.
      start_phase(p, Phase::Return, frame.centre(p.out.start), at, r);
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
  w.noise = scenario.noise;
  w.actuation_rng = core::Rng(config.noise_seed, "noise.actuation");
  w.localisation_rng = core::Rng(config.noise_seed, "noise.localisation");
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const core::RobotModel m = scenario.robots.model(static_cast<int>(i));
    w.models.push_back(m);
    if (scenario.robots.uniform_holonomic()) {
      w.laws.push_back(w.law);  // today's robots, bit for bit
    } else if (m.drive == core::Drive::Differential) {
      // The drive phase's speed profile: forward speed and the wheels' acceleration.
      w.laws.push_back({std::min(m.max_speed, m.max_wheel_speed), m.max_wheel_accel,
                        config.brake_fraction, config.approach_gain});
    } else {
      w.laws.push_back({m.max_speed, m.max_accel, config.brake_fraction, config.approach_gain});
    }
    w.any_differential = w.any_differential || m.drive == core::Drive::Differential;
  }
  w.wheels.resize(starts.size());
  w.offsets.assign(starts.size(), core::Point::Zero());
  w.before.resize(starts.size());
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
    circle.m_radius = static_cast<float>(w.models[i].radius);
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
double PhysicsWorld::radius(int robot) const { return m_impl->models[robot].radius; }
const core::RobotModel& PhysicsWorld::model(int robot) const { return m_impl->models[robot]; }
double PhysicsWorld::heading(int robot) const { return m_impl->wheels[robot].heading; }
core::Point PhysicsWorld::estimate(int robot) const { return m_impl->estimate(robot); }
core::Cell PhysicsWorld::believed_cell(int robot) const {
  return m_impl->frame.cell_at(m_impl->estimate(robot));
}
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
  for (int r = 0; r < robots(); ++r) {
    s.robots.push_back({w.position(r), w.velocity(r), w.wheels[r].heading, w.estimate(r)});
  }
  s.steps = w.steps;
  s.turn_time_s = w.turn_time_s;
  s.turn_energy_j = w.turn_energy_j;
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
  const double heading = w.wheels[robot].heading;
  w.wheels[robot] = {};
  w.wheels[robot].heading = heading;
  w.offsets[robot] = core::Point::Zero();
}

void PhysicsWorld::set_heading(int robot, double heading) {
  Impl& w = *m_impl;
  FIELDCOV_ASSERT(robot >= 0 && robot < robots());
  FIELDCOV_ASSERT(w.primitives[robot].phase == Phase::Done);
  w.wheels[robot] = {};
  w.wheels[robot].heading = wrap_angle(heading);
}

void PhysicsWorld::begin_step(std::span<const Move> moves) {
  Impl& w = *m_impl;
  FIELDCOV_ASSERT(static_cast<int>(moves.size()) == robots());
  w.step_begin = w.steps;
  w.step_energy_begin = w.energy_j;
  w.rr_begin = w.contacts.robot_robot;
  w.rs_begin = w.contacts.robot_static;
  w.step_turn_time_begin = w.turn_time_s;
  w.step_turn_energy_begin = w.turn_energy_j;
  for (int r = 0; r < robots(); ++r) {
    Primitive& p = w.primitives[r];
    FIELDCOV_ASSERT(p.phase == Phase::Done);
    // The robot plans from where it believes it is; the cells it sweeps are true ones.
    const core::Point at = w.estimate(r);
    p.out = {};
    p.out.start = w.frame.cell_at(at);
    p.out.origin = w.frame.cell_at(w.position(r));
    p.out.target = {p.out.start.col + moves[r].dcol, p.out.start.row + moves[r].drow};
    p.hold = true;
    w.record_cell(p, p.out.origin);
    w.start_phase(p, Phase::Drive, w.frame.centre(p.out.target), at, r);
  }
}

bool PhysicsWorld::advance() {
  Impl& w = *m_impl;
  const int n = robots();
  // Act: one force per robot from its velocity controller.
  const bool slip = w.noise.actuation.slip > 0.0;
  const bool velocity_noise = w.noise.actuation.velocity > 0.0;
  const bool localisation = w.noise.localisation.any();
  for (int r = 0; r < n; ++r) {
    Primitive& p = w.primitives[r];
    b2Body* body = w.bodies[r];
    const core::Point at = w.position(r);
    const core::Point v = w.velocity(r);
    const bool act = p.phase != Phase::Done || p.hold;
    if (localisation) w.before[r] = at;
    if (w.differential(r)) {
      Wheels& wh = w.wheels[r];
      const double omega_before = wh.omega;
      const core::Point v_des = w.differential_velocity(r, p, w.estimate(r), act);
      // Slip: the wheels spin, the robot neither pushes nor turns this step.
      const bool slipped = slip && w.actuation_rng.uniform() < w.noise.actuation.slip;
      if (slipped) wh.omega = 0.0;
      const core::RobotModel& m = w.models[r];
      // Without sideways slip: the force that reaches the wheels' velocity, capped well above
      // the wheels' own acceleration (pushes by others are resisted, not cancelled at once).
      const core::Point force =
          slipped ? core::Point(core::Point::Zero())
                  : actuator_force(body->GetMass(), v, v_des, w.dt, 4.0 * m.max_wheel_accel);
      w.energy_j += std::abs(force.dot(v)) * w.dt;
      // Turning: the disc's rotational work, and the time spent turning in place.
      const double inertia = 0.5 * body->GetMass() * m.radius * m.radius;
      const double turn_work = inertia * std::abs(wh.omega - omega_before) * std::abs(wh.omega);
      w.energy_j += turn_work;
      w.turn_energy_j += turn_work;
      if (p.turning && p.phase != Phase::Done) w.turn_time_s += w.dt;
      wh.heading = wrap_angle(wh.heading + wh.omega * w.dt);
      body->ApplyForceToCenter(to_b2(force), true);
      continue;
    }
    const ApproachLaw& law = w.laws[r];
    core::Point v_des = act ? approach_velocity(p.goal - (localisation ? w.estimate(r) : at), law)
                            : core::Point(core::Point::Zero());
    if (velocity_noise) {
      const double along = w.noise.actuation.velocity * w.actuation_normal(w.actuation_rng);
      const double across = w.noise.actuation.velocity * w.actuation_normal(w.actuation_rng);
      v_des = (1.0 + along) * v_des + across * core::Point(-v_des.y(), v_des.x());
    }
    core::Point force = actuator_force(body->GetMass(), v, v_des, w.dt, law.max_accel);
    if (slip && w.actuation_rng.uniform() < w.noise.actuation.slip) force = core::Point::Zero();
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
    const float top = static_cast<float>(w.laws[r].max_speed);
    if (speed > top) body->SetLinearVelocity(top / speed * vb);
    if (localisation) w.drift(r);
    Primitive& p = w.primitives[r];
    if (p.phase == Phase::Done) continue;
    w.record_cell(p, w.frame.cell_at(w.position(r)));
    const core::Point at = localisation ? w.estimate(r) : w.position(r);
    const double d = (p.goal - at).norm();
    if (d < tolerance && w.velocity(r).norm() < slow) {
      if (p.phase == Phase::Drive) p.out.arrived = true;
      p.phase = Phase::Done;
      p.hold = true;
      p.turning = false;
      continue;
    }
    if (d < p.best - progress) {
      p.best = d;
      p.best_step = w.steps;
    }
    if (p.turning) {
      // A turn in place progresses by angle.
      const double e = std::abs(end_error(bearing_error(p.goal - at, w.wheels[r].heading)));
      if (e < p.best_turn - kTurnProgress) {
        p.best_turn = e;
        p.best_step = w.steps;
      }
    }
    if (w.steps >= p.deadline) {
      p.out.timed_out = true;
      w.fail_phase(p, at, r);
    } else if (w.steps - p.best_step >= window && d > 2.0 * tolerance) {
      p.out.stalled = true;
      w.fail_phase(p, at, r);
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
    const core::Point believed = w.estimate(r);
    p.out.end = w.frame.cell_at(at);
    p.out.believed = w.frame.cell_at(believed);
    p.out.end_error_m = (p.goal - believed).norm();
    report.robots.push_back(p.out);
  }
  report.robot_robot_contacts = static_cast<int>(w.contacts.robot_robot - w.rr_begin);
  report.robot_static_contacts = static_cast<int>(w.contacts.robot_static - w.rs_begin);
  report.energy_j = w.energy_j - w.step_energy_begin;
  report.turn_time_s = w.turn_time_s - w.step_turn_time_begin;
  report.turn_energy_j = w.turn_energy_j - w.step_turn_energy_begin;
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
