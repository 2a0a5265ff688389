# sim_bridge: humanoid in MuJoCo 2.2 on the terrain scene (issue 17): a 5 deg ramp up, a plateau, the ramp down, a 2 cm step up and down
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
# 5 deg: 0.6 m of ramp rises 0.6 tan(5 deg) = 0.05249 m
terrain:
  profile: [[0.5, 0.0], [1.1, 0.05249], [1.5, 0.05249], [2.1, 0.0], [2.5, 0.0], [2.5, 0.02], [3.1, 0.02], [3.1, 0.0]]
  width: 3.0
