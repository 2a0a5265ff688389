# sim_bridge: quadruped in MuJoCo 2.2
robot: quadruped
urdf: config/robots/quadruped/quadruped.urdf
floating_base: true
engine: mujoco
mode: lockstep
servo_dt: 0.001
physics_substeps: 1
lockstep_timeout: 2.0
command_timeout: 0.05
damping_kd: 0.5
foot_frames: [fl_foot, fr_foot, hl_foot, hr_foot]
foot_contact_threshold: 3.0
imu_frame: imu
ground_friction: 1.0
joint_damping: 0.01
joint_armature: 0.005
initial:
  base_height: auto
  sole_clearance: 0.02
  joints:
    fl_hip_flex: 0.8
    fr_hip_flex: 0.8
    hl_hip_flex: 0.8
    hr_hip_flex: 0.8
    fl_knee: -1.6
    fr_knee: -1.6
    hl_knee: -1.6
    hr_knee: -1.6
