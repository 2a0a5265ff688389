# sim_bridge: quadruped in ODE 0.16
# (format: lib/sim/include/rpc/sim/sim_robot.hpp; the robot file gives URDF, feet, IMU, couplings,
# servo_dt and the initial posture = its nominal posture)
robot: quadruped
engine: ode
physics_substeps: 1
foot_contact_threshold: 3.0
ground_friction: 1.0
joint_damping: 0.01
joint_armature: 0.005
initial: {base_xy: [0, 0], base_yaw: 0, base_height: auto}
bridge: {mode: lockstep, lockstep_timeout: 2.0}
