// make_backend: the physics engine named by a config ("mujoco" or "ode") for a robot spec.
#pragma once

#include <memory>
#include <string>

#include "rpc/sim/physics_backend.hpp"

namespace rpc::sim {

/// Throws std::invalid_argument for an unknown engine name (the caller names the config key),
/// std::runtime_error from the backend for a robot it cannot build.
std::unique_ptr<PhysicsBackend> make_backend(const std::string& engine, const SimRobotSpec& spec);

}  // namespace rpc::sim
