#include "rpc/hw_bridge/joint_layout.hpp"

#include <algorithm>
#include <map>

#include "rpc/config/config.hpp"

namespace rpc::hw_bridge {
namespace {

using rpc::config::ConfigError;

void check_motor_limits(const rpc::model::Joint& j, const rpc::can::MotorConfig& m,
                        const std::string& where) {
  const double eps = 1e-9;
  if (m.limits.q_min < j.lower - eps || m.limits.q_max > j.upper + eps) {
    throw ConfigError(where + ".limits.q: [" + std::to_string(m.limits.q_min) + ", " +
                      std::to_string(m.limits.q_max) + "] exceeds the URDF range [" +
                      std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]");
  }
  if (m.limits.tau_max > j.effort_limit + eps) {
    throw ConfigError(where + ".limits.tau: " + std::to_string(m.limits.tau_max) +
                      " exceeds the URDF effort " + std::to_string(j.effort_limit));
  }
  const double t_joint = m.gear_ratio * std::min(-m.ranges.t_min, m.ranges.t_max);
  if (t_joint < m.limits.tau_max - eps) {
    throw ConfigError(where + ".ranges.t: gear * t range = " + std::to_string(t_joint) +
                      " N m cannot express limits.tau = " + std::to_string(m.limits.tau_max));
  }
}

}  // namespace

JointLayout build_joint_layout(const rpc::model::Model& model, const rpc::can::BridgeConfig& can,
                               const std::vector<rpc::model::JointCoupling>& coupled,
                               const std::string& file) {
  JointLayout L;
  std::map<std::string, int> joint_index;
  for (const auto& j : model.joints()) {
    joint_index[j.name] = static_cast<int>(L.joint_names.size());
    L.joint_names.push_back(j.name);
    L.effort_limit.push_back(j.effort_limit);
  }
  const int n = L.num_joints();
  L.motor_of_joint.assign(static_cast<std::size_t>(n), -1);
  L.driver_of_joint.assign(static_cast<std::size_t>(n), -1);
  L.coupling_ratio.assign(static_cast<std::size_t>(n), 0.0);
  L.coupling_offset.assign(static_cast<std::size_t>(n), 0.0);
  for (std::size_t i = 0; i < can.motors.size(); ++i) {
    const auto& m = can.motors[i];
    const std::string where = file + ": motors[" + std::to_string(i) + "]";
    auto it = joint_index.find(m.joint);
    if (it == joint_index.end()) {
      throw ConfigError(where + ".joint: '" + m.joint + "' is not a joint of " + model.urdf_path());
    }
    const auto& j = model.joints()[static_cast<std::size_t>(it->second)];
    if (j.effort_limit <= 0.0) {
      throw ConfigError(where + ".joint: '" + m.joint +
                        "' is passive (URDF effort 0): it has no motor");
    }
    check_motor_limits(j, m, where);
    L.motor_of_joint[static_cast<std::size_t>(it->second)] = static_cast<int>(i);
    L.joint_of_motor.push_back(it->second);
  }
  for (std::size_t c = 0; c < coupled.size(); ++c) {
    const std::string where = file + ": the robot's coupling of '" + coupled[c].slave + "' to '" + coupled[c].master + "'";
    auto p = joint_index.find(coupled[c].slave);
    auto d = joint_index.find(coupled[c].master);
    if (p == joint_index.end() || d == joint_index.end())
      throw ConfigError(where + ": unknown joint");
    if (L.motor_of_joint[static_cast<std::size_t>(d->second)] < 0) {
      throw ConfigError(where + ": driver '" + coupled[c].master + "' has no motor");
    }
    if (L.motor_of_joint[static_cast<std::size_t>(p->second)] >= 0) {
      throw ConfigError(where + ": the coupled joint has a motor of its own");
    }
    const auto pj = static_cast<std::size_t>(p->second);
    L.driver_of_joint[pj] = d->second;
    L.coupling_ratio[pj] = coupled[c].ratio;
    L.coupling_offset[pj] = coupled[c].offset;
  }
  for (int j = 0; j < n; ++j) {
    const auto ju = static_cast<std::size_t>(j);
    if (L.effort_limit[ju] > 0.0 && L.motor_of_joint[ju] < 0) {
      throw ConfigError(file + ": motors: actuated joint '" + L.joint_names[ju] + "' has no motor");
    }
    if (L.effort_limit[ju] <= 0.0 && L.driver_of_joint[ju] < 0) {
      throw ConfigError(file + ": motors: passive joint '" + L.joint_names[ju] +
                        "' has no motor and no coupling to a driver (robot.yaml couplings or a URDF <mimic>)");
    }
  }
  return L;
}

}  // namespace rpc::hw_bridge
