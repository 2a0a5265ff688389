# sim_bridge: 7-DoF arm (fixed base) in ODE 0.16
robot: arm
urdf: config/robots/arm/arm.urdf
floating_base: false
engine: ode
mode: lockstep
servo_dt: 0.001
physics_substeps: 1
lockstep_timeout: 2.0
command_timeout: 0.05
damping_kd: 2.0
foot_frames: []
imu_frame: base_link
ground_friction: 1.0
joint_damping: 0.1
joint_armature: 0.01
initial:
  joints:
    joint2: 0.3
    joint4: -1.5
    joint6: 1.8
