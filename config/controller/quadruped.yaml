# Controller: quadruped, WBIC on four point contacts
robot: quadruped
urdf: config/robots/quadruped/quadruped.urdf
floating_base: true
wbc: wbic
servo_dt: 0.001
joint_gains: {kp: 5, kd: 0.2}
torso_frame: trunk
com_height: 0.26
nominal_posture:
  fl_hip_flex: 0.8
  fr_hip_flex: 0.8
  hl_hip_flex: 0.8
  hr_hip_flex: 0.8
  fl_knee: -1.6
  fr_knee: -1.6
  hl_knee: -1.6
  hr_knee: -1.6
contacts:
  - {name: fl_foot, type: point, frame: fl_foot, mu: 0.6, max_fz: 150}
  - {name: fr_foot, type: point, frame: fr_foot, mu: 0.6, max_fz: 150}
  - {name: hl_foot, type: point, frame: hl_foot, mu: 0.6, max_fz: 150}
  - {name: hr_foot, type: point, frame: hr_foot, mu: 0.6, max_fz: 150}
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
