# motor_emulator: the arm's motors (wired as config/hw/arm.yaml says) on MuJoCo physics
# (format: hw_bridge/include/rpc/hw_bridge/emulator_config.hpp)
bridge_config: config/hw/arm.yaml
sim_config: config/sim/arm_mujoco.yaml
imu_channel: IMU
imu_idle_period: 0.005
foot_wrench_channel: ""
ground_truth: true
silent_after: 0
temperature: 30
