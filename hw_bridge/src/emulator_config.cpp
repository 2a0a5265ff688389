#include "rpc/hw_bridge/emulator_config.hpp"

#include <cmath>

#include "rpc/config/config.hpp"

namespace rpc::hw_bridge {

EmulatorConfig load_emulator_config(const std::string& path) {
  using rpc::config::ConfigError;
  const auto c = rpc::config::Config::load(path);
  c.check_keys({"bridge_config", "sim_config", "imu_channel", "imu_idle_period",
                "foot_wrench_channel", "ground_truth", "silent_after", "temperature"});
  EmulatorConfig e;
  e.file = path;
  e.bridge = load_hw_config(c.get<std::string>("bridge_config"));
  e.sim = rpc::sim_bridge::load_sim_config(c.get<std::string>("sim_config"));
  e.imu_channel = c.get_or<std::string>("imu_channel", e.imu_channel);
  e.imu_idle_period_s = c.get_or<double>("imu_idle_period", e.imu_idle_period_s);
  e.foot_wrench_channel = c.get_or<std::string>("foot_wrench_channel", "");
  e.ground_truth = c.get_or<bool>("ground_truth", e.ground_truth);
  e.silent_after_s = c.get_or<double>("silent_after", e.silent_after_s);
  e.temperature = c.get_or<int>("temperature", e.temperature);
  if (e.temperature < 0 || e.temperature > 255)
    throw ConfigError(c.where("temperature", "must be in 0..255"));
  if (e.sim.spec.urdf_path != e.bridge.urdf) {
    throw ConfigError(c.where(
        "sim_config",
        "URDF '" + e.sim.spec.urdf_path + "' differs from the bridge's '" + e.bridge.urdf + "'"));
  }
  if (std::abs(e.sim.servo_dt - e.bridge.can.safety.servo_dt) > 1e-12) {
    throw ConfigError(c.where("sim_config", "servo_dt differs from the bridge's safety.servo_dt"));
  }
  return e;
}

}  // namespace rpc::hw_bridge
