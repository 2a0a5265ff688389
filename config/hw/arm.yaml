# hw_bridge: 7-DoF arm + gripper on one CAN bus (format: hw_bridge/include/rpc/hw_bridge/hw_config.hpp,
# motors/safety: lib/can/include/rpc/can/bridge_config_loader.hpp). Joint names, order and limits
# come from the URDF; every actuated joint has a motor. Limits below stay within the URDF
# (q, effort); qd fault threshold = 1.5 x the URDF velocity limit (gravity sag while gains ramp in).
# Mapping exercised on purpose: gears 6 / 1 / 100 (linear gripper screw), joints 2, 4 and 6
# reversed, joint 2 with an encoder offset.
robot: arm
bridge: {mode: lockstep, lockstep_timeout: 2.0}
reply_wait: 0.0005
lockstep_reply_wait: 0.1
startup_timeout: 5.0
imu: {source: lcm, channel: IMU, timeout: 0.1, stale_action: flag}
foot_force: {source: none}
transport: udp
socketcan: {can0: can0}
udp: {host: 127.0.0.1, port_base: 47100}
safety:
  max_missed_replies: 3
  command_timeout: 0.05
  position_margin: 0.1
  fault_on_motor_error: true
buses:
  - {name: can0, reply_can_id: 0, reply_length: 8}
motor_defaults:
  bus: can0
  gear_ratio: 6.0
  damping_kd: 10.0
  ranges: {p: [-12.5, 12.5], v: [-50, 50], kp_max: 500, kd_max: 5, t: [-18, 18]}
motors:
  - {joint: joint1, can_id: 1, limits: {q: [-2.8973, 2.8973], qd: 3.26, tau: 87}}
  - {joint: joint2, can_id: 2, direction: -1, offset: 0.5, limits: {q: [-1.7628, 1.7628], qd: 3.26, tau: 87}}
  - {joint: joint3, can_id: 3, limits: {q: [-2.8973, 2.8973], qd: 3.26, tau: 87}}
  - {joint: joint4, can_id: 4, direction: -1, limits: {q: [-3.0718, -0.0698], qd: 3.26, tau: 87}}
  - {joint: joint5, can_id: 5, gear_ratio: 1.0, damping_kd: 2.0, limits: {q: [-2.8973, 2.8973], qd: 3.9, tau: 12}}
  - {joint: joint6, can_id: 6, gear_ratio: 1.0, direction: -1, damping_kd: 2.0, limits: {q: [-0.0175, 3.7525], qd: 3.9, tau: 12}}
  - {joint: joint7, can_id: 7, gear_ratio: 1.0, damping_kd: 2.0, limits: {q: [-2.8973, 2.8973], qd: 3.9, tau: 12}}
  - joint: finger_joint      # prismatic: 100 motor rad per m of travel (lead screw)
    can_id: 8
    gear_ratio: 100.0
    damping_kd: 20.0
    ranges: {p: [-12.5, 12.5], v: [-50, 50], kp_max: 5, kd_max: 0.5, t: [-1, 1]}
    limits: {q: [0.0, 0.04], qd: 0.3, tau: 20}
