// Bindings of the rest of fieldcov: training (app's train pipeline without its run folder),
// Q-tables (learner/qtable.h), the baselines (baselines/baseline.h), drawing and video (render/).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <memory>
#include <string>

#include "app/summary.h"
#include "app/train_run.h"
#include "baselines/baseline.h"
#include "bindings.h"
#include "core/error.h"
#include "learner/qlearning.h"
#include "learner/qtable.h"
#include "render/image.h"
#include "render/renderer.h"
#include "render/video.h"

namespace py = pybind11;

namespace fieldcov::python {

py::array_t<std::uint8_t> render_scene(const render::Scene& scene, int width, int height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw py::value_error("render: width and height must be in 16..8192 pixels");
  thread_local std::unique_ptr<render::Renderer> renderer;
  if (!renderer) renderer = std::make_unique<render::Renderer>();
  render::Image image;
  {
    py::gil_scoped_release release;
    renderer->render(scene, width, height, image);
  }
  py::array_t<std::uint8_t> out({height, width, 3});
  std::uint8_t* p = out.mutable_data();
  const std::uint8_t* src = image.rgba.data();
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  for (std::size_t i = 0; i < pixels; ++i) {
    p[3 * i] = src[4 * i];
    p[3 * i + 1] = src[4 * i + 1];
    p[3 * i + 2] = src[4 * i + 2];
  }
  return out;
}

namespace {

/// A numpy H x W x 3 (or x 4) uint8 image as a render::Image.
render::Image to_image(const py::handle& frame) {
  const auto a = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(frame);
  if (!a || a.ndim() != 3 || (a.shape(2) != 3 && a.shape(2) != 4))
    throw py::value_error("expected an H x W x 3 (or x 4) uint8 image");
  render::Image img;
  img.height = static_cast<int>(a.shape(0));
  img.width = static_cast<int>(a.shape(1));
  const int ch = static_cast<int>(a.shape(2));
  img.rgba.resize(static_cast<std::size_t>(img.width) * img.height * 4);
  const std::uint8_t* p = a.data();
  for (std::size_t i = 0; i < static_cast<std::size_t>(img.width) * img.height; ++i) {
    img.rgba[4 * i] = p[ch * i];
    img.rgba[4 * i + 1] = p[ch * i + 1];
    img.rgba[4 * i + 2] = p[ch * i + 2];
    img.rgba[4 * i + 3] = ch == 4 ? p[ch * i + 3] : 255;
  }
  return img;
}

// --- training ---

/// Episodes as columns (numpy arrays) a pandas.DataFrame takes directly; the episodes.csv
/// columns, the physics ones only in the physics world.
py::dict episode_columns(std::span<const env::EpisodeStats> episodes, bool physics) {
  const auto n = static_cast<py::ssize_t>(episodes.size());
  py::array_t<std::int64_t> episode(n), steps(n), covered(n), free(n), q_states(n);
  py::array_t<double> reward(n), epsilon(n);
  py::array_t<std::uint8_t> completed(n);
  py::array_t<double> sim(n), energy(n);
  py::array_t<std::int64_t> collisions(n), failed(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const env::EpisodeStats& e = episodes[static_cast<std::size_t>(i)];
    episode.mutable_data()[i] = e.episode;
    steps.mutable_data()[i] = e.steps;
    reward.mutable_data()[i] = e.reward;
    epsilon.mutable_data()[i] = e.epsilon;
    covered.mutable_data()[i] = e.covered;
    free.mutable_data()[i] = e.target;
    q_states.mutable_data()[i] = static_cast<std::int64_t>(e.q_states);
    completed.mutable_data()[i] = e.completed ? 1 : 0;
    sim.mutable_data()[i] = e.sim_time_s;
    energy.mutable_data()[i] = e.energy_j;
    collisions.mutable_data()[i] = e.collisions;
    failed.mutable_data()[i] = e.failed_primitives;
  }
  py::dict d;
  d["episode"] = episode;
  d["steps"] = steps;
  d["reward"] = reward;
  d["epsilon"] = epsilon;
  d["covered"] = covered;
  d["free"] = free;
  d["q_states"] = q_states;
  d["completed"] = completed.attr("astype")("bool");
  if (physics) {
    d["sim_time_s"] = sim;
    d["collisions"] = collisions;
    d["energy_j"] = energy;
    d["failed_primitives"] = failed;
  }
  return d;
}

struct PyQTable {
  learner::AnyQTable table;
};

template <class World>
py::tuple train_in(const LoadedScenario& s, const app::RunOptions& o) {
  const World world(s.scenario);
  std::optional<app::TrainRun<World>> run;
  {
    py::gil_scoped_release release;
    run.emplace(app::run_training(o, s.scenario, world, nullptr));
  }
  learner::record_field(run->table, (run->cycle ? run->cycle->world(0) : world).map());
  const app::TrainSummary summary = app::train_summary(o, s.scenario, world, *run);
  py::dict columns =
      episode_columns(run->result.episodes, std::is_same_v<World, env::PhysicsCoverageWorld>);
  auto table = std::make_unique<PyQTable>(PyQTable{std::move(run->table)});
  return py::make_tuple(app::summary_json_text(summary), columns, std::move(table));
}

py::tuple train(const LoadedScenario& s, const std::string& world, std::uint64_t seed,
                const std::string& learner_name, std::optional<int> layouts) {
  const bool physics = parse_world(world);
  if (!learner::parse_learner_name(learner_name))
    throw core::InputError({"learner", 0, 0}, "learner", "paper or tuned",
                           "'" + learner_name + "'");
  app::RunOptions o;
  o.scenario = s.path;
  o.world = world;
  o.seed = seed;
  o.quiet = true;
  o.learner = learner_name;
  o.layouts = layouts;
  o.figures = false;
  // What the user set explicitly wins over a named learner, as with the CLI's --set.
  for (const core::Override& ov : s.overrides) o.sets.push_back(ov.key + "=" + ov.value);
  return physics ? train_in<env::PhysicsCoverageWorld>(s, o) : train_in<env::GridWorld>(s, o);
}

// --- Q-tables ---

/// The key of one window (side x side cell types, centre included) for a table of W words.
template <int W>
discretizer::ObsKey<W> window_key(const std::uint8_t* window, int side) {
  std::array<discretizer::CellType, discretizer::key_cells(discretizer::kMaxDelta)> cells;
  const int n = side * side;
  const int centre = n / 2;
  int j = 0;
  for (int i = 0; i < n; ++i) {
    if (i == centre) continue;
    if (window[i] >= discretizer::kCellTypes)
      throw py::value_error("observation: cell type " + std::to_string(window[i]) +
                            " is outside 0.." + std::to_string(discretizer::kCellTypes - 1));
    cells[static_cast<std::size_t>(j++)] = static_cast<discretizer::CellType>(window[i]);
  }
  return discretizer::pack<W>(
      std::span<const discretizer::CellType>(cells.data(), static_cast<std::size_t>(j)));
}

/// Q-values of one window or a batch (..., side, side): an array (..., actions).
py::array_t<double> table_values(const PyQTable& t, const py::handle& observation) {
  const auto obs =
      py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(observation);
  const int delta = learner::table_delta(t.table);
  const int side = 2 * delta + 1;
  if (learner::table_design(t.table) != learner::StateDesign::Observation) {
    throw py::value_error(std::string("QTable: values and greedy take observations; this table's "
                                      "keys are of learner.state = ") +
                          learner::state_design_name(learner::table_design(t.table)));
  }
  if (!obs || obs.ndim() < 2 || obs.shape(obs.ndim() - 1) != side ||
      obs.shape(obs.ndim() - 2) != side) {
    throw py::value_error("QTable: expected observations of shape (..., " + std::to_string(side) +
                          ", " + std::to_string(side) + ") for the table's delta " +
                          std::to_string(delta));
  }
  std::vector<py::ssize_t> shape(obs.shape(), obs.shape() + obs.ndim() - 2);
  const int actions = learner::table_actions(t.table);
  shape.push_back(actions);
  py::array_t<double> out(shape);
  const py::ssize_t m = obs.size() / (side * side);
  std::visit(
      [&](const auto& table) {
        using Table = std::decay_t<decltype(table)>;
        for (py::ssize_t i = 0; i < m; ++i) {
          const auto key = window_key<Table::kWords>(obs.data() + i * side * side, side);
          const auto* row = table.find(key);
          std::memcpy(out.mutable_data() + i * actions, row->data(), sizeof(double) * actions);
        }
      },
      t.table);
  return out;
}

py::object table_greedy(const PyQTable& t, const py::handle& observation) {
  const py::array_t<double> q = table_values(t, observation);
  const int actions = learner::table_actions(t.table);
  std::vector<py::ssize_t> shape(q.shape(), q.shape() + q.ndim() - 1);
  const py::ssize_t m = q.size() / actions;
  if (shape.empty()) return py::int_(learner::greedy_action(q.data(), actions));
  py::array_t<std::int64_t> out(shape);
  for (py::ssize_t i = 0; i < m; ++i)
    out.mutable_data()[i] = learner::greedy_action(q.data() + i * actions, actions);
  return out;
}

// --- baselines ---

struct PyBaseline {
  baselines::Baseline policy;
  const void* core = nullptr;
  std::int64_t episode = -1;
  std::int64_t steps = -1;
};

template <class World>
py::array_t<std::int64_t> baseline_act(PyBaseline& b, const EnvCore<World>& c) {
  // A new env, a new episode, or a state the policy did not see last (steps went back):
  // start the policy on it.
  if (b.core != &c || b.episode != c.episode() || c.state().steps < b.steps) {
    b.policy.reset(c.world(), c.state());
    b.core = &c;
    b.episode = c.episode();
  }
  b.steps = c.state().steps;
  std::vector<env::Action> act(static_cast<std::size_t>(c.robots()));
  b.policy.act(c.world(), c.state(), act);
  py::array_t<std::int64_t> out(c.robots());
  for (int i = 0; i < c.robots(); ++i) out.mutable_data()[i] = static_cast<std::int64_t>(act[i]);
  return out;
}

}  // namespace

void bind_extras(py::module_& m) {
  m.def(
      "train",
      [](const LoadedScenario& s, const std::string& world, std::uint64_t seed,
         const std::string& learner, std::optional<int> layouts) {
        return train(s, world, seed, learner, layouts);
      },
      py::arg("scenario"), py::arg("world") = "grid", py::arg("seed") = 1,
      py::arg("learner") = "paper", py::arg("layouts") = py::none());

  py::class_<PyQTable>(m, "QTable")
      .def_static(
          "load", [](const std::string& path) { return PyQTable{learner::load_qtable(path)}; },
          py::arg("path"), "Reads a qtable.bin (core::InputError, a ValueError, when it is bad).")
      .def("save", [](const PyQTable& t, const std::string& path) {
        learner::save_qtable(t.table, path);
      }, py::arg("path"))
      .def_property_readonly("delta", [](const PyQTable& t) { return learner::table_delta(t.table); })
      .def_property_readonly("actions",
                             [](const PyQTable& t) { return learner::table_actions(t.table); })
      .def_property_readonly("states",
                             [](const PyQTable& t) { return learner::table_states(t.table); })
      .def_property_readonly("design",
                             [](const PyQTable& t) {
                               return std::string(
                                   learner::state_design_name(learner::table_design(t.table)));
                             })
      .def("__len__", [](const PyQTable& t) { return learner::table_states(t.table); })
      .def("values", &table_values, py::arg("observation"),
           "Q-values of a window (side x side cell types) or a batch (..., side, side); an unseen "
           "window reads all zeros, as in the learner.")
      .def("greedy", &table_greedy, py::arg("observation"),
           "The greedy action (the first maximal value, the learner's tie-break) of a window, or "
           "an array of them for a batch.");

  py::class_<PyBaseline>(m, "Baseline")
      .def(py::init([](const std::string& name) {
             const auto kind = baselines::parse_baseline(name);
             if (!kind)
               throw core::InputError({"policy", 0, 0}, "policy", "frontier or planner",
                                      "'" + name + "'");
             return PyBaseline{baselines::Baseline(*kind)};
           }),
           py::arg("name"))
      .def_property_readonly("name",
                             [](const PyBaseline& b) {
                               return std::string(baselines::baseline_name(b.policy.kind()));
                             })
      .def("act", &baseline_act<env::GridWorld>, py::arg("env"))
      .def("act", &baseline_act<env::PhysicsCoverageWorld>, py::arg("env"));

  m.def(
      "write_png",
      [](const std::string& path, const py::handle& frame) {
        render::write_png(path, to_image(frame));
      },
      py::arg("path"), py::arg("image"));

  py::class_<render::VideoWriter>(m, "VideoWriter")
      .def(py::init([](const std::string& path, int width, int height, double fps) {
             if (!(fps > 0.0 && fps <= 240.0)) throw py::value_error("fps must be in (0, 240]");
             render::VideoConfig config;
             config.width = width;
             config.height = height;
             config.fps = fps;
             return std::make_unique<render::VideoWriter>(path, config);
           }),
           py::arg("path"), py::arg("width"), py::arg("height"), py::arg("fps") = 10.0)
      .def("write",
           [](render::VideoWriter& v, const py::handle& frame) { v.write(to_image(frame)); },
           py::arg("frame"))
      .def("close", &render::VideoWriter::close)
      .def_property_readonly("frames", &render::VideoWriter::frames);

  py::register_exception<render::RenderError>(m, "RenderError", PyExc_RuntimeError);
}

}  // namespace fieldcov::python
