#include "physics/controller.h"

// approach_velocity and actuator_force are inline in the header (the physics step's hot loop).
