// The extension module fieldcov._fieldcov: the environments' C++ side (env_core.h), scenarios and
// input errors. Training, Q-tables, baselines and drawing are bound in extras.cpp. The Python
// package (python/fieldcov/) builds the PettingZoo-style and vector APIs on top.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <string>

#include "bindings.h"
#include "core/error.h"
#include "core/version.h"
#include "env_core.h"
#include "learner/runner.h"

namespace py = pybind11;

namespace fieldcov::python {

namespace {

template <class T>
py::array_t<T> new_array(std::vector<py::ssize_t> shape) {
  return py::array_t<T>(shape);
}

/// Checks and converts one joint action (a sequence of robots() integers).
void read_actions(const py::handle& actions, int robots, int moves, std::vector<env::Action>& out) {
  const auto arr = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(actions);
  if (!arr || arr.ndim() != 1 || arr.shape(0) != robots) {
    throw py::value_error("step: expected " + std::to_string(robots) +
                          " actions (one per robot, in robot order)");
  }
  out.resize(static_cast<std::size_t>(robots));
  const std::int64_t* a = arr.data();
  for (int i = 0; i < robots; ++i) {
    if (a[i] < 0 || a[i] >= moves) {
      throw py::value_error("step: robot_" + std::to_string(i) + "'s action " +
                            std::to_string(a[i]) + " is outside 0.." + std::to_string(moves - 1));
    }
    out[static_cast<std::size_t>(i)] = static_cast<env::Action>(a[i]);
  }
}

template <class World>
constexpr bool kPhysics = std::is_same_v<World, env::PhysicsCoverageWorld>;

/// The per-robot physics outcome of the last joint step.
py::list last_outcomes(const env::PhysicsCoverageState& s) {
  py::list out;
  for (const auto& r : s.last.robots) {
    py::dict d;
    d["arrived"] = r.arrived;
    d["stalled"] = r.stalled;
    d["timed_out"] = r.timed_out;
    d["end_error_m"] = r.end_error_m;
    d["swept"] = r.swept.size();
    out.append(d);
  }
  return out;
}

template <class World>
void bind_env(py::module_& m, const char* name) {
  using Core = EnvCore<World>;
  py::class_<Core>(m, name)
      .def(py::init<const LoadedScenario&, std::optional<std::uint64_t>>(), py::arg("scenario"),
           py::arg("layout_seed") = py::none())
      .def_property_readonly("robots", &Core::robots)
      .def_property_readonly("delta", [](const Core& c) { return c.world().delta(); })
      .def_property_readonly("actions", [](const Core& c) { return c.world().actions(); })
      .def_property_readonly("side", &Core::side)
      .def_property_readonly("target_cells", [](const Core& c) { return c.world().target_cells(); })
      .def_property_readonly("cols", [](const Core& c) { return c.world().map().cols; })
      .def_property_readonly("rows", [](const Core& c) { return c.world().map().rows; })
      .def_property_readonly("steps", [](const Core& c) { return c.state().steps; })
      .def_property_readonly("covered", [](const Core& c) { return c.world().covered(c.state()); })
      .def_property_readonly("done", [](const Core& c) { return c.world().is_done(c.state()); })
      .def_property_readonly("episode", &Core::episode)
      .def_property_readonly("physics", [](const Core&) { return kPhysics<World>; })
      .def_property_readonly("max_steps_default",
                             [](const Core& c) {
                               return learner::default_eval_cap(c.world(), c.scenario().learner);
                             })
      .def_property_readonly("bounds",
                             [](const Core& c) {
                               return py::make_tuple(c.world().bounds().counting,
                                                     c.world().bounds().parity);
                             })
      .def("reset", &Core::reset, py::arg("layout_seed") = py::none())
      .def(
          "step",
          [](Core& c, const py::handle& actions) {
            thread_local std::vector<env::Action> act;
            read_actions(actions, c.robots(), c.world().actions(), act);
            // A physics joint step simulates a primitive: let other Python threads run.
            if constexpr (kPhysics<World>) {
              py::gil_scoped_release release;
              return c.step(act);
            } else {
              return c.step(act);
            }
          },
          py::arg("actions"), "One joint step; returns True when every target cell is covered.")
      .def(
          "play",
          [](Core& c, const py::handle& actions, bool observe) {
            // The C++ side of the Python-vs-C++ ratio (bench/bench_python.py): the same joint
            // steps, each followed (observe=True) by reading every window as the env does.
            const auto arr =
                py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(
                    actions);
            if (!arr || arr.ndim() != 2 || arr.shape(1) != c.robots())
              throw py::value_error("play: expected actions of shape (T, robots)");
            const std::int64_t* a = arr.data();
            const auto n = static_cast<std::size_t>(arr.size());
            for (std::size_t i = 0; i < n; ++i) {
              if (a[i] < 0 || a[i] >= c.world().actions())
                throw py::value_error("play: an action is outside the move set");
            }
            py::gil_scoped_release release;
            std::vector<env::Action> act(static_cast<std::size_t>(c.robots()));
            std::vector<std::uint8_t> obs(static_cast<std::size_t>(c.robots() * c.side() * c.side()));
            std::int64_t steps = 0;
            for (py::ssize_t t = 0; t < arr.shape(0); ++t) {
              for (int i = 0; i < c.robots(); ++i)
                act[static_cast<std::size_t>(i)] = static_cast<env::Action>(a[t * c.robots() + i]);
              const bool done = c.step(act);
              if (observe) c.observe(obs.data());
              ++steps;
              if (done) break;
            }
            return steps;
          },
          py::arg("actions"), py::arg("observe") = true)
      .def(
          "transition",
          [](Core& c, const py::handle& actions) {
            // One call per env step for the Python wrapper: step (unless actions is None, after
            // a reset), then everything the dicts are built from.
            bool done = c.world().is_done(c.state());
            if (!actions.is_none()) {
              thread_local std::vector<env::Action> act;
              read_actions(actions, c.robots(), c.world().actions(), act);
              if constexpr (kPhysics<World>) {
                py::gil_scoped_release release;
                done = c.step(act);
              } else {
                done = c.step(act);
              }
            }
            const int n = c.robots(), side = c.side(), moves = c.world().actions();
            auto obs = new_array<std::uint8_t>({n, side, side});
            auto rewards = new_array<double>({n});
            auto masks = new_array<std::uint8_t>({n, moves});
            c.observe(obs.mutable_data());
            std::memcpy(rewards.mutable_data(), c.rewards().data(), sizeof(double) * n);
            py::tuple cells(n);
            for (int i = 0; i < n; ++i) {
              mask_from_window(obs.data() + i * side * side, side, moves,
                               masks.mutable_data() + i * moves);
              const core::Cell cell = c.world().cell_of(c.state(), i);
              cells[static_cast<std::size_t>(i)] = py::make_tuple(cell.col, cell.row);
            }
            return py::make_tuple(obs, rewards, masks, cells, c.world().covered(c.state()),
                                  c.state().steps, done);
          },
          py::arg("actions"))
      .def("rewards",
           [](const Core& c) {
             auto out = new_array<double>({c.robots()});
             std::memcpy(out.mutable_data(), c.rewards().data(), sizeof(double) * c.robots());
             return out;
           })
      .def("observe",
           [](const Core& c) {
             auto out = new_array<std::uint8_t>({c.robots(), c.side(), c.side()});
             c.observe(out.mutable_data());
             return out;
           })
      .def("masks",
           [](const Core& c) {
             const int side = c.side();
             std::vector<std::uint8_t> window(static_cast<std::size_t>(side * side));
             auto out = new_array<std::uint8_t>({c.robots(), c.world().actions()});
             for (int i = 0; i < c.robots(); ++i) {
               Reader<World>::window(c.world(), c.state(), i, window.data());
               mask_from_window(window.data(), side, c.world().actions(),
                                out.mutable_data() + i * c.world().actions());
             }
             return out;
           })
      .def("cells",
           [](const Core& c) {
             auto out = new_array<std::int32_t>({c.robots(), 2});
             std::int32_t* p = out.mutable_data();
             for (int i = 0; i < c.robots(); ++i) {
               const core::Cell cell = c.world().cell_of(c.state(), i);
               p[2 * i] = cell.col;
               p[2 * i + 1] = cell.row;
             }
             return out;
           })
      .def("starts",
           [](const Core& c) {
             py::list out;
             for (const core::Cell& s : c.world().starts()) out.append(py::make_tuple(s.col, s.row));
             return out;
           })
      .def("coverage_map",
           [](const Core& c) {
             const auto& map = c.world().map();
             auto out = new_array<std::uint8_t>({map.rows, map.cols});
             std::uint8_t* p = out.mutable_data();
             for (int r = 0; r < map.rows; ++r) {
               for (int col = 0; col < map.cols; ++col) {
                 const auto cls = map.cells[static_cast<std::size_t>(r) * map.cols + col];
                 discretizer::CellType t = discretizer::CellType::Uncovered;
                 if (cls == discretizer::CellClass::Obstacle) {
                   t = discretizer::CellType::Obstacle;
                 } else if (cls == discretizer::CellClass::OutOfBounds) {
                   t = discretizer::CellType::OutOfBounds;
                 } else if (c.state().visits[static_cast<std::size_t>(
                                c.world().to_padded({col, r}))] > 0) {
                   t = discretizer::CellType::Covered;
                 }
                 p[r * map.cols + col] = static_cast<std::uint8_t>(t);
               }
             }
             for (int i = 0; i < c.robots(); ++i) {
               const core::Cell cell = c.world().cell_of(c.state(), i);
               p[cell.row * map.cols + cell.col] =
                   static_cast<std::uint8_t>(discretizer::CellType::Robot);
             }
             return out;
           })
      .def("visits",
           [](const Core& c) {
             const auto& map = c.world().map();
             auto out = new_array<std::int32_t>({map.rows, map.cols});
             std::int32_t* p = out.mutable_data();
             for (int r = 0; r < map.rows; ++r) {
               for (int col = 0; col < map.cols; ++col) {
                 p[r * map.cols + col] =
                     c.state().visits[static_cast<std::size_t>(c.world().to_padded({col, r}))];
               }
             }
             return out;
           })
      .def("metrics",
           [](const Core& c) -> py::object {
             if constexpr (kPhysics<World>) {
               const auto& m = c.world().metrics(c.state());
               py::dict d;
               d["sim_time_s"] = m.sim_time_s;
               d["collisions"] = m.collisions;
               d["energy_j"] = m.energy_j;
               d["failed_primitives"] = m.failed_primitives;
               return d;
             } else {
               return py::none();
             }
           })
      .def("last_step",
           [](const Core& c) -> py::object {
             if constexpr (kPhysics<World>) {
               const auto& l = c.state().last;
               py::dict d;
               d["outcomes"] = last_outcomes(c.state());
               d["robot_robot_contacts"] = l.robot_robot_contacts;
               d["robot_static_contacts"] = l.robot_static_contacts;
               d["energy_j"] = l.energy_j;
               d["sim_time_s"] = l.sim_time_s;
               return d;
             } else {
               return py::none();
             }
           })
      .def(
          "render",
          [](const Core& c, int width, int height) { return render_state(c, width, height); },
          py::arg("width") = 640, py::arg("height") = 640);
}

template <class World>
void bind_vector(py::module_& m, const char* name) {
  using Core = VectorCore<World>;
  const auto view = [](auto& vec, std::vector<py::ssize_t> shape, py::handle self) {
    using T = std::decay_t<decltype(vec[0])>;
    return py::array_t<T>(shape, vec.data(), self);
  };
  py::class_<Core>(m, name)
      .def(py::init([](const LoadedScenario& s, int copies, int threads, std::int64_t max_steps) {
             if (copies < 1) throw py::value_error("num_envs must be at least 1");
             if (threads < 1) throw py::value_error("threads must be at least 1");
             if (max_steps < 1) throw py::value_error("max_steps must be at least 1");
             return std::make_unique<Core>(s, copies, threads, max_steps);
           }),
           py::arg("scenario"), py::arg("num_envs"), py::arg("threads"), py::arg("max_steps"))
      .def_property_readonly("num_envs", &Core::copies)
      .def_property_readonly("robots", &Core::robots)
      .def_property_readonly("side", &Core::side)
      .def_property_readonly("actions", &Core::actions)
      .def(
          "reset",
          [](Core& c, std::optional<std::vector<std::uint64_t>> seeds) {
            if (seeds && static_cast<int>(seeds->size()) != c.copies())
              throw py::value_error("reset: expected one seed per copy");
            py::gil_scoped_release release;
            c.reset(seeds ? &*seeds : nullptr);
          },
          py::arg("seeds") = py::none())
      .def(
          "step",
          [](Core& c, const py::handle& actions) {
            const auto arr =
                py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(
                    actions);
            if (!arr || arr.ndim() != 2 || arr.shape(0) != c.copies() ||
                arr.shape(1) != c.robots()) {
              throw py::value_error("step: expected actions of shape (" +
                                    std::to_string(c.copies()) + ", " +
                                    std::to_string(c.robots()) + ")");
            }
            const std::int64_t* a = arr.data();
            const std::size_t n = static_cast<std::size_t>(c.copies()) * c.robots();
            for (std::size_t i = 0; i < n; ++i) {
              if (a[i] < 0 || a[i] >= c.actions()) {
                throw py::value_error("step: action " + std::to_string(a[i]) + " of copy " +
                                      std::to_string(i / c.robots()) + " is outside 0.." +
                                      std::to_string(c.actions() - 1));
              }
            }
            py::gil_scoped_release release;
            c.step(a);
          },
          py::arg("actions"))
      .def("buffers",
           [view](py::object self) {
             Core& c = self.cast<Core&>();
             const py::ssize_t K = c.copies(), N = c.robots(), S = c.side();
             py::dict d;
             d["observations"] = view(c.observations, {K, N, S, S}, self);
             d["rewards"] = view(c.rewards, {K, N}, self);
             d["terminations"] = view(c.terminations, {K}, self);
             d["truncations"] = view(c.truncations, {K}, self);
             d["cells"] = view(c.cells, {K, N, 2}, self);
             d["covered"] = view(c.covered, {K}, self);
             d["steps"] = view(c.steps, {K}, self);
             d["episodes"] = view(c.episodes, {K}, self);
             return d;
           })
      .def("target_cells", [](const Core& c, int k) { return c.world(k).target_cells(); });
}

}  // namespace

}  // namespace fieldcov::python

PYBIND11_MODULE(_fieldcov, m) {
  using namespace fieldcov;
  using namespace fieldcov::python;
  m.doc() = "fieldcov's C++ core: worlds, scenarios, training, Q-tables, baselines, rendering";
  m.attr("__version__") = kVersion;
  py::register_exception<core::InputError>(m, "InputError", PyExc_ValueError);

  py::class_<LoadedScenario>(m, "Scenario")
      .def(py::init([](const std::string& path,
                       const std::vector<std::pair<std::string, std::string>>& overrides,
                       int robots, int delta) { return load(path, overrides, robots, delta); }),
           py::arg("path"), py::arg("overrides") = std::vector<std::pair<std::string, std::string>>{},
           py::arg("robots") = 0, py::arg("delta") = 0)
      .def_property_readonly("path", [](const LoadedScenario& s) { return s.path; })
      .def_property_readonly("name", [](const LoadedScenario& s) { return s.scenario.name; })
      .def_property_readonly("robots", [](const LoadedScenario& s) { return s.scenario.robots.count; })
      .def_property_readonly("delta", [](const LoadedScenario& s) { return s.scenario.sensing.radius; })
      .def_property_readonly("actions",
                             [](const LoadedScenario& s) { return s.scenario.robots.actions; })
      .def_property_readonly("seed", [](const LoadedScenario& s) { return s.scenario.seed; })
      .def_property_readonly("cell_size",
                             [](const LoadedScenario& s) { return s.scenario.field.cell_size; })
      .def_property_readonly("seeded_layout",
                             [](const LoadedScenario& s) { return seeded_layout(s.scenario); })
      .def_property_readonly("overrides",
                             [](const LoadedScenario& s) {
                               py::list out;
                               for (const auto& o : s.overrides)
                                 out.append(py::make_tuple(o.key, o.value));
                               return out;
                             })
      .def_property_readonly("learner",
                             [](const LoadedScenario& s) {
                               const auto& l = s.scenario.learner;
                               py::dict d;
                               d["alpha"] = l.alpha;
                               d["gamma"] = l.gamma;
                               d["epsilon"] = l.epsilon;
                               d["decay"] = l.decay;
                               d["episodes"] = l.episodes;
                               d["max_steps"] = l.max_steps;
                               d["state"] = core::learner_state_name(l.state);
                               return d;
                             })
      .def_property_readonly("reward", [](const LoadedScenario& s) {
        return py::make_tuple(s.scenario.reward.new_cell, s.scenario.reward.revisit);
      });

  m.def("parse_world", &parse_world, py::arg("world"));

  bind_env<env::GridWorld>(m, "GridEnv");
  bind_env<env::PhysicsCoverageWorld>(m, "PhysicsEnv");
  bind_vector<env::GridWorld>(m, "GridVector");
  bind_vector<env::PhysicsCoverageWorld>(m, "PhysicsVector");
  bind_extras(m);
}
