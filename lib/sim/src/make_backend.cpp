#include "rpc/sim/make_backend.hpp"

#include <stdexcept>

#include "rpc/sim/mujoco_backend.hpp"
#include "rpc/sim/ode_backend.hpp"

namespace rpc::sim {

std::unique_ptr<PhysicsBackend> make_backend(const std::string& engine, const SimRobotSpec& spec) {
  if (engine == "mujoco") return std::make_unique<MujocoBackend>(spec);
  if (engine == "ode") return std::make_unique<OdeBackend>(spec);
  throw std::invalid_argument("unknown physics engine '" + engine + "' (expected mujoco or ode)");
}

}  // namespace rpc::sim
