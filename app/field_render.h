#pragma once
// `fieldcov render`: a scenario drawn as loaded, to check it by eye.
#include <optional>
#include <string>

#include "core/scenario.h"
#include "env/grid_world.h"
#include "env/physics_world.h"

namespace fieldcov::app {

/// `fieldcov render`: the scenario as loaded, with its raster, starts and windows.
int cmd_render(const core::Scenario& scenario, const env::GridWorld& world, const std::string& out,
               const std::optional<std::string>& size);
int cmd_render(const core::Scenario& scenario, const env::PhysicsCoverageWorld& world,
               const std::string& out, const std::optional<std::string>& size);

}  // namespace fieldcov::app
