#pragma once
// What module.cpp and extras.cpp share: drawing a world's state into a numpy image, and the
// bindings of training, Q-tables, baselines and video (extras.cpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "app/grid_scene.h"
#include "app/physics_scene.h"
#include "env_core.h"
#include "render/scene.h"

namespace fieldcov::python {

/// `scene` drawn at width x height as an H x W x 3 uint8 array (one renderer per thread, made on
/// first use; throws render::RenderError, a RuntimeError in Python, without a GL context).
pybind11::array_t<std::uint8_t> render_scene(const render::Scene& scene, int width, int height);

/// The env's current state drawn as `fieldcov render` and eval's frames draw it.
template <class World>
pybind11::array_t<std::uint8_t> render_state(const EnvCore<World>& c, int width, int height) {
  app::GridSceneOptions options;
  options.overlay = {c.scenario().name + "  step " + std::to_string(c.state().steps) +
                     "  covered " + std::to_string(c.world().covered(c.state())) + "/" +
                     std::to_string(c.world().target_cells())};
  const render::Scene scene =
      app::scene_of(c.world(), c.state(), c.scenario().field.cell_size, options);
  return render_scene(scene, width, height);
}

/// Binds train, QTable, the baselines, render_field and the video writer.
void bind_extras(pybind11::module_& m);

}  // namespace fieldcov::python
