// motor_emulator configuration (config/hw/<robot>_emulator.yaml), validated at start-up.
//
//   bridge_config: config/hw/arm.yaml      # the wiring the emulator plays: buses, motors (ids,
//                                          # ranges, direction, gear, offset), transport + ports.
//                                          # The "hardware" is wired as the bridge file says.
//   sim_config: config/sim/arm_mujoco.yaml # robot physics + initial posture (sim_bridge's file;
//                                          # the same robot file as the bridge config)
//   imu_channel: IMU                       # imu_t from the simulated IMU ("" = none)
//   imu_idle_period: 0.005                 # [s wall] IMU also published while no command arrives
//   foot_wrench_channel: FOOT_WRENCH       # foot F/T "sensor": a sensors_t with only num_feet and
//                                          # foot_wrench (sole frame) each physics tick ("" = none)
//   ground_truth: true                     # GROUND_TRUTH + EMULATOR_SENSORS each physics tick
//   silent_after: 0                        # [s robot] stop replying after this time (0 = never)
//   temperature: 30                        # [deg C] in 8-byte replies
// Paths are relative to the working directory (the repo root for tests and launches).
#pragma once

#include <string>

#include "rpc/hw_bridge/hw_config.hpp"
#include "rpc/sim/sim_robot.hpp"

namespace rpc::hw_bridge {

struct EmulatorConfig {
  std::string file;
  HwBridgeConfig bridge;
  rpc::sim::SimConfig sim;
  std::string imu_channel = "IMU";
  double imu_idle_period_s = 0.005;
  std::string foot_wrench_channel;
  bool ground_truth = true;
  double silent_after_s = 0.0;
  int temperature = 30;
};

/// Throws rpc::config::ConfigError naming file and key. Checks that the bridge and sim configs
/// name the same robot file.
EmulatorConfig load_emulator_config(const std::string& path);

}  // namespace rpc::hw_bridge
