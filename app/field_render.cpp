#include "app/field_render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/format.h"
#include "app/grid_scene.h"
#include "app/physics_scene.h"
#include "app/recording.h"
#include "app/world_text.h"
#include "env/world.h"
#include "render/renderer.h"

namespace fieldcov::app {

namespace {

template <env::CoverageWorld World>
int render_any(const core::Scenario& scenario, const World& world, const std::string& out,
               const std::optional<std::string>& size_text) {
  const discretizer::GridMap& map = world.map();
  check_writable_file(out, "--out");
  typename World::State state;
  world.reset(state);
  GridSceneOptions so;
  so.coverage = false;
  const int unreachable = world.free_cells() - world.target_cells();
  so.overlay = {scenario.name + ": " + std::to_string(map.cols) + " x " + std::to_string(map.rows) +
                    " cells of " + fmt_double(scenario.field.cell_size) + " m",
                std::to_string(world.free_cells()) + " free cells (" + std::to_string(unreachable) +
                    " unreachable), " + std::to_string(world.robots()) +
                    " robots at their starts, δ = " + std::to_string(world.delta()) + " · " +
                    world_name<World>()};
  render::Renderer renderer;
  const render::Scene scene = scene_of(world, state, scenario.field.cell_size, so);
  // Without --size: 800 pixels wide with the field's aspect for small fields; a large field fills
  // as much of 1920 x 1080 as its aspect allows.
  PixelSize size{800, 800};
  if (size_text) {
    size = parse_size(*size_text, "--size", false);
  } else {
    const double aspect = static_cast<double>(map.rows) / std::max(1, map.cols);
    size.height = static_cast<int>(std::lround(std::clamp(800 * aspect, 200.0, 1600.0))) + 100;
    size = default_picture_size(map, scene, size);
  }
  render::write_png(out, renderer.render(scene, size.width, size.height));
  std::printf("%s: %dx%d pixels, %d x %d cells; written to %s\n", scenario.name.c_str(), size.width,
              size.height, map.cols, map.rows, out.c_str());
  return 0;
}

}  // namespace

int cmd_render(const core::Scenario& scenario, const env::GridWorld& world, const std::string& out,
               const std::optional<std::string>& size) {
  return render_any(scenario, world, out, size);
}
int cmd_render(const core::Scenario& scenario, const env::PhysicsCoverageWorld& world,
               const std::string& out, const std::optional<std::string>& size) {
  return render_any(scenario, world, out, size);
}

}  // namespace fieldcov::app
