# Controller: 7-DoF arm (fixed base), IHWBC without contacts
robot: arm
wbc: ihwbc
joint_gains: {kp: 20, kd: 1}
tasks:
  - {name: ee_pos, type: link_pos, frame: ee, kp: 200, kd: 30, weight: 100}
  - {name: ee_ori, type: link_ori, frame: ee, kp: 200, kd: 30, weight: 50}
  - {name: joint, type: joint, kp: 20, kd: 5, weight: 0.1}
locomotion:
  initialize_duration: 0.5
manipulation:
  hands:
    - {name: ee, pos_task: ee_pos, ori_task: ee_ori, reference: world, duration: 2.0}
  gripper_joint: finger_joint
  gripper_open: 0.04
  gripper_closed: 0.0
ihwbc:
  integrator: {vel_cutoff_hz: 2, pos_cutoff_hz: 1, max_pos_err: 0.2}
