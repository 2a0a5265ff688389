# motor_emulator: the humanoid's 25 motors (wired as config/hw/humanoid.yaml says, 8 buses) on
# MuJoCo physics (format: hw_bridge/include/rpc/hw_bridge/emulator_config.hpp)
bridge_config: config/hw/humanoid.yaml
sim_config: config/sim/humanoid_mujoco.yaml
imu_channel: IMU
imu_idle_period: 0.005
foot_wrench_channel: FOOT_WRENCH
ground_truth: true
silent_after: 0
temperature: 30
