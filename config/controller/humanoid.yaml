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
