# Controller: humanoid, IHWBC (format: controller/include/rpc/controller/controller_config.hpp)
robot: humanoid
wbc: ihwbc
joint_gains: {kp: 20, kd: 1}
contacts:
  - {foot: l_foot, mu: 0.6, max_fz: 800}
  - {foot: r_foot, mu: 0.6, max_fz: 800}
tasks:
  - {name: com, type: com, kp: [100, 100, 100], kd: [20, 20, 20], weight: [100, 100, 100]}
  - {name: torso_ori, type: link_ori, frame: torso, kp: 100, kd: 20, weight: 50}
  - {name: r_hand_pos, type: link_pos, frame: r_hand_contact, kp: 400, kd: 80, weight: 50}  # kd 80: damped under an unmodelled load (docs/walking.md)
  - {name: r_hand_ori, type: link_ori, frame: r_hand_contact, kp: 400, kd: 40, weight: 10}  # (kp 50: 16 deg under the load)
  - {name: l_foot_pos, type: link_pos, frame: l_foot_contact, kp: 300, kd: 30, weight: 100}
  - {name: l_foot_ori, type: link_ori, frame: l_foot_contact, kp: 300, kd: 30, weight: 100}
  - {name: r_foot_pos, type: link_pos, frame: r_foot_contact, kp: 300, kd: 30, weight: 100}
  - {name: r_foot_ori, type: link_ori, frame: r_foot_contact, kp: 300, kd: 30, weight: 100}
  - {name: joint, type: joint, kp: 50, kd: 10, weight: 0.5}
locomotion:
  initialize_duration: 0.3
  stand_up_duration: 0.7
  contact_ramp_duration: 0.05
  sway_amplitude: [0, 0.03, 0]
  sway_frequency: 0.4
manipulation:
  hands:
    - {name: r_hand, pos_task: r_hand_pos, ori_task: r_hand_ori, reference: torso, duration: 2.0,
       ki: 2000.0, ki_max_acc: 15.0}  # integral action: holds a payload (kp 400, kd 80: ki < 32000)
  postures:                # operator posture-<name>: joint-space arms (the hands' tasks off)
    arms_out: {duration: 0.6, joints: {l_shoulder_roll: 1.5, r_shoulder_roll: -1.5}}
    arms_down: {duration: 0.6, joints: {l_shoulder_roll: 0.15, r_shoulder_roll: -0.15}}
ihwbc:
  lambda_qddot: 1.0e-6
  lambda_rf: 1.0e-6
  w_contact: 1000
  integrator: {vel_cutoff_hz: 2, pos_cutoff_hz: 1, max_pos_err: 0.2}
wbic: {w_floating: 1.0, w_rf: 1.0e-6}
walking:                   # DCM walking (controller/include/rpc/controller/walking_config.hpp)
  feet:
    - {contact: l_foot, pos_task: l_foot_pos, ori_task: l_foot_ori}
    - {contact: r_foot, pos_task: r_foot_pos, ori_task: r_foot_ori}
  swing_height: 0.05
  plan_margin: 0.05
  plan_timeout: 1.0
  touchdown_height: 0.005
  touchdown_min_phase: 0.5
  search_speed: 0.2                 # late contact: keep descending at 0.2 m/s, at most 4 cm
  max_search_depth: 0.04
  slope_tolerance: 0.035            # rad (2 deg): a stance sole tilted less is flat ground,
  plane_tolerance: 0.01             #   and its plane must pass within 1 cm of the landed sole
  max_steps: 32
  dcm_feedback: 3.0
  weight_ramp: 0.05                 # foot task weights ramp over 50 ms at lift-off and touchdown
  max_velocity: [0.25, 0.1, 0.35]   # walk-velocity limits: vx, vy [m/s], yaw rate [rad/s]
  velocity_ramp: [0.3, 0.2, 0.6]    # walk-velocity change per second (applied per footstep)
mpc:                       # convex-MPC walking (operator mpc-start / mpc-velocity / mpc-stop;
                           # format: controller/include/rpc/controller/mpc_locomotion_config.hpp)
  feet:                    # gait order: left, right; footholds beside the CoM (heading frame)
    - {contact: l_foot, pos_task: l_foot_pos, ori_task: l_foot_ori, foothold: [0.0, 0.08]}
    - {contact: r_foot, pos_task: r_foot_pos, ori_task: r_foot_ori, foothold: [0.0, -0.08]}
  horizon: 12
  dt: 0.05                 # [s] MPC rate 20 Hz, run inside the controller tick
  gait: biped_walk         # double support, left swing, double support, right swing
  gait_period: 1.0         # 2 (t_ss + t_ds): t_ss 0.4 s
  double_support: 0.1
  height: 0.0              # 0: the robot file's com_height
  start_delay: 0.3
  state_weight: [20, 20, 20, 10, 10, 50, 1, 1, 1, 2, 2, 2]   # rpy, CoM, omega, v
  terminal_weight_scale: 1.0
  input_weight: 1.0e-5
  ihwbc: {lambda_rf: 1.0e-3}   # the sole wrenches follow the MPC's
  body_reference: mpc      # CoM task along the MPC's prediction (the lateral sway is planned)
  angular_velocity: average  # x0's omega = I_g^-1 k_G: the swinging legs turn the pelvis (docs/mpc.md)
  inertia: nominal         # predicted: VI-MPC (controller --mpc-inertia)
  force_ramp: 0.05
  swing: {apex_height: 0.05, liftoff_speed: 0.0, touchdown_speed: 0.1, search_speed: 0.2,
          max_search_depth: 0.04, touchdown_depth: 0.005, touchdown_height: 0.005}
  foot_placement: {rule: capture_point, max_reach: 0.15}   # foot at the planned capture point at
                           # touchdown + the foothold above (Raibert with k_capture 0.2 drifted
                           # sideways at 0.08 m/s in MuJoCo: docs/mpc.md)
  contact_events: {early_min_progress: 0.5, late_timeout: 0.1}
  velocity: {max: [0.4, 0.2, 0.6], accel: [0.3, 0.2, 0.6]}
  position_error_max: 0.05
  yaw_error_max: 0.2
  stop: {speed: 0.05, settle_time: 0.5}
