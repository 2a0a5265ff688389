# TEST COPY of config/sim/humanoid_mujoco.yaml with IMU and encoder noise (tests/estimation).
robot: humanoid
urdf: config/robots/humanoid/humanoid.urdf
floating_base: true
engine: mujoco
mode: lockstep
servo_dt: 0.001
physics_substeps: 1
lockstep_timeout: 2.0
command_timeout: 0.05
damping_kd: 3.0
foot_frames: [l_foot_contact, r_foot_contact]
foot_contact_threshold: 5.0
imu_frame: imu
coupled_joints: [[l_knee_proximal, l_knee_distal], [r_knee_proximal, r_knee_distal]]
ground_friction: 1.0
joint_damping: 0.05
joint_armature: 0.01
initial:
  base_xy: [0, 0]
  base_yaw: 0
  base_height: auto
  sole_clearance: 0.0
  joints:
    l_hip_pitch: -0.35
    l_knee_proximal: 0.35
    l_knee_distal: 0.35
    l_ankle_pitch: -0.35
    r_hip_pitch: -0.35
    r_knee_proximal: 0.35
    r_knee_distal: 0.35
    r_ankle_pitch: -0.35
    l_shoulder_roll: 0.15
    r_shoulder_roll: -0.15
    l_elbow: -0.6
    r_elbow: -0.6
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
