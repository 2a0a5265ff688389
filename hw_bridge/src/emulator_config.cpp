#include "rpc/hw_bridge/emulator_config.hpp"

#include <cmath>

#include "rpc/config/config.hpp"
#include "rpc/robot/robot_description.hpp"

namespace rpc::hw_bridge {

EmulatorConfig load_emulator_config(const std::string& path) {
  using rpc::config::ConfigError;
  const auto c = rpc::config::Config::load(path);
  c.check_keys({"bridge_config", "sim_config", "imu_channel", "imu_idle_period",
                "foot_wrench_channel", "ground_truth", "silent_after", "temperature"});
  EmulatorConfig e;
  e.file = path;
  e.bridge = load_hw_config(c.get<std::string>("bridge_config"));
  {
    const auto sc = rpc::config::Config::load(c.get<std::string>("sim_config"));
    const auto robot = rpc::robot::load_robot_of(sc);
    if (robot.file != e.bridge.description.file) {
      c.fail("sim_config", "robot '" + robot.file + "' differs from the bridge's '" + e.bridge.description.file + "'");
    }
    e.sim = rpc::sim::load_sim_config(sc, robot);
  }
  e.imu_channel = c.get_or<std::string>("imu_channel", e.imu_channel);
  e.imu_idle_period_s = c.get_or<double>("imu_idle_period", e.imu_idle_period_s);
  e.foot_wrench_channel = c.get_or<std::string>("foot_wrench_channel", "");
  e.ground_truth = c.get_or<bool>("ground_truth", e.ground_truth);
  e.silent_after_s = c.get_or<double>("silent_after", e.silent_after_s);
  e.temperature = c.get_or<int>("temperature", e.temperature);
  if (e.temperature < 0 || e.temperature > 255)
    throw ConfigError(c.where("temperature", "must be in 0..255"));
  return e;
}

}  // namespace rpc::hw_bridge
