// Robot onboarding report: what `./rpc robot check URDF` prints.
//
// check_robot() loads the URDF through rpc::model (Model::from_urdf), MuJoCo
// (rpc::sim::MujocoBackend) and ODE (rpc::sim::OdeBackend), simulates 200 steps
// in each with zero torque, and writes to `out`: bodies (mass, CoM), joints
// (type, limits, effort, velocity, passive/slave), frames, total mass,
// couplings, the collision geometry, then every problem found with its fix.
// A problem is an ERROR (the robot cannot be used as it is: the model or a
// simulator refuses it, the mass matrix is singular, a simulation blows up) or
// a WARNING (it loads, but something is probably unintended: a joint without
// velocity or effort limit, a link with mass and no collision geometry, a
// visual mesh that does not resolve). Returns the number of errors.
// Configuration-time tool: allocates, prints, never throws (errors are reported).
#pragma once

#include <ostream>
#include <string>

namespace rpc::tools {

struct RobotCheckOptions {
  std::string urdf_path;
  bool floating_base = true;  ///< --floating (default) or --fixed
  int sim_steps = 200;        ///< steps simulated in each engine
};

/// Prints the report; returns the number of errors (0: the robot is usable).
int check_robot(const RobotCheckOptions& options, std::ostream& out);

}  // namespace rpc::tools
