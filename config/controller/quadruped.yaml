# Controller: quadruped, WBIC on four point contacts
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
