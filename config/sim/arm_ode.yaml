# sim_bridge: 7-DoF arm (fixed base) in ODE 0.16
# (format: lib/sim/include/rpc/sim/sim_robot.hpp; the robot file gives URDF, feet, IMU, couplings,
# servo_dt and the initial posture = its nominal posture)
robot: arm
engine: ode
physics_substeps: 1
ground_friction: 1.0
joint_damping: 0.1
joint_armature: 0.01
bridge: {mode: lockstep, lockstep_timeout: 2.0}
