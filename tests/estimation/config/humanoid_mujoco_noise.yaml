# TEST COPY of config/sim/humanoid_mujoco.yaml with IMU and encoder noise (tests/estimation).
# (format: lib/sim/include/rpc/sim/sim_robot.hpp; the robot file gives URDF, feet, IMU, couplings,
# servo_dt and the initial posture = its nominal posture)
robot: humanoid
engine: mujoco
physics_substeps: 1
foot_contact_threshold: 5.0
ground_friction: 1.0
joint_damping: 0.05
joint_armature: 0.01
initial: {base_xy: [0, 0], base_yaw: 0, base_height: auto}
fixture:
  enabled: false
noise:
  seed: 7
  gyro_std: 0.005        # [rad/s] per sample (~0.16 deg/s/sqrt(Hz) at 1 kHz)
  gyro_bias: [0.002, -0.003, 0.001]
  accel_std: 0.05        # [m/s^2] per sample
  accel_bias: [0.03, -0.02, 0.05]
  joint_pos_std: 0.0005  # [rad] (~14-bit encoder)
  joint_vel_std: 0.02    # [rad/s]
bridge: {mode: lockstep, lockstep_timeout: 2.0}
