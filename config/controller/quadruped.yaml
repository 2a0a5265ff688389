# Controller: quadruped, WBIC on four point contacts; convex-MPC trot (mpc: below, operator
# mpc-start / mpc-velocity / mpc-stop; format: controller/include/rpc/controller/mpc_locomotion_config.hpp)
robot: quadruped
wbc: wbic
joint_gains: {kp: 5, kd: 0.2}
contacts:
  - {foot: fl_foot, mu: 0.6, max_fz: 150}
  - {foot: fr_foot, mu: 0.6, max_fz: 150}
  - {foot: hl_foot, mu: 0.6, max_fz: 150}
  - {foot: hr_foot, mu: 0.6, max_fz: 150}
tasks:
  - {name: com, type: com, kp: [100, 100, 100], kd: [20, 20, 20], weight: [100, 100, 100]}
  - {name: torso_ori, type: link_ori, frame: trunk, kp: 100, kd: 20, weight: 50}
  # swing-foot tasks: enabled only while the MPC swings the foot (mpc.feet)
  - {name: fl_foot_pos, type: link_pos, frame: fl_foot, kp: 400, kd: 40, weight: 10}
  - {name: fr_foot_pos, type: link_pos, frame: fr_foot, kp: 400, kd: 40, weight: 10}
  - {name: hl_foot_pos, type: link_pos, frame: hl_foot, kp: 400, kd: 40, weight: 10}
  - {name: hr_foot_pos, type: link_pos, frame: hr_foot, kp: 400, kd: 40, weight: 10}
  - {name: joint, type: joint, kp: 50, kd: 5, weight: 0.1}
locomotion:
  initialize_duration: 0.3
  stand_up_duration: 0.7
  contact_ramp_duration: 0.05
  sway_amplitude: [0, 0.02, 0]
  sway_frequency: 0.4
ihwbc:
  integrator: {vel_cutoff_hz: 2, pos_cutoff_hz: 1, max_pos_err: 0.2}
wbic: {w_floating: 1.0, w_rf: 1.0e-6}
mpc:
  feet:                      # gait order: fl, fr, hl, hr
    - {contact: fl_foot, pos_task: fl_foot_pos}
    - {contact: fr_foot, pos_task: fr_foot_pos}
    - {contact: hl_foot, pos_task: hl_foot_pos}
    - {contact: hr_foot, pos_task: hr_foot_pos}
  horizon: 10
  dt: 0.03                   # [s] MPC rate 33 Hz, run inside the controller tick
  gait: trot
  gait_period: 0.3
  height: 0.0                # 0: the robot file's com_height
  start_delay: 0.1
  state_weight: [2.5, 2.5, 10, 2, 2, 50, 0.1, 0.1, 0.3, 2, 2, 1]   # rpy, CoM, omega, v
  terminal_weight_scale: 1.0
  input_weight: 1.0e-5
  wbic: {w_floating: 0.1, w_rf: 1.0}
  force_ramp: 0.01
  swing: {apex_height: 0.06, liftoff_speed: 0.0, touchdown_speed: 0.2, search_speed: 0.3,
          max_search_depth: 0.04, touchdown_depth: 0.01, touchdown_height: 0.002}
  foot_placement: {k_velocity: 0.03, k_capture: 0.0, k_centrifugal: 0.5, max_reach: 0.15}
  contact_events: {early_min_progress: 0.5, late_timeout: 0.1}
  velocity: {max: [1.0, 0.5, 1.0], accel: [1.0, 1.0, 2.0]}
  position_error_max: 0.05
  yaw_error_max: 0.2
  stop: {speed: 0.05, settle_time: 0.3}
