#include "dqsd/world/scenario.hpp"

namespace dqsd::world {

const char* to_string(ControlMode m) { return m == ControlMode::course ? "course" : "rudder"; }

}  // namespace dqsd::world
