# sim_bridge: humanoid in MuJoCo 2.2 carrying an unmodelled 2 kg payload in the right hand (issue 17)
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
  seed: 1
bridge: {mode: lockstep, lockstep_timeout: 2.0}
payload: {link: r_hand, mass: 2.0, offset: [0, 0, -0.1], half_size: 0.04}  # at the hand's contact frame
