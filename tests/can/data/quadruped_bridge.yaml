# Example hw_bridge CAN config: Mini-Cheetah-scale quadruped, 12 motors on 4 buses (3 per bus,
# the most a 1 Mbit/s classic CAN bus carries at 1 kHz with command + reply per motor).
# Schema: lib/can/include/rpc/can/bridge_config_loader.hpp, docs/hw_bridge.md.
safety:
  servo_dt: 0.001
  max_missed_replies: 3
  command_timeout: 0.05
  gain_ramp_time: 1.0
  position_margin: 0.1
buses:
  - {name: can0, reply_can_id: 0, reply_length: 8}
  - {name: can1, reply_can_id: 0, reply_length: 8}
  - {name: can2, reply_can_id: 0, reply_length: 6}
  - {name: can3, reply_can_id: 0, reply_length: 6}
motor_defaults:
  gear_ratio: 6.0
  damping_kd: 0.5
  ranges: {p: [-95.5, 95.5], v: [-45, 45], kp_max: 500, kd_max: 5, t: [-18, 18], i: [-40, 40]}
  torque_per_reply_unit: 0.45   # A -> N·m (motor side)
motors:
  - {joint: fr_hip_ab, bus: can0, can_id: 1, limits: {q: [-0.8, 0.8], qd: 30, tau: 18}}
  - {joint: fr_hip_fe, bus: can0, can_id: 2, direction: -1, limits: {q: [-1.6, 1.6], qd: 30, tau: 18}}
  - {joint: fr_knee, bus: can0, can_id: 3, gear_ratio: 9.33, direction: -1, limits: {q: [-2.7, -0.4], qd: 20, tau: 28}}
  - {joint: fl_hip_ab, bus: can1, can_id: 1, direction: -1, limits: {q: [-0.8, 0.8], qd: 30, tau: 18}}
  - {joint: fl_hip_fe, bus: can1, can_id: 2, limits: {q: [-1.6, 1.6], qd: 30, tau: 18}}
  - {joint: fl_knee, bus: can1, can_id: 3, gear_ratio: 9.33, limits: {q: [-2.7, -0.4], qd: 20, tau: 28}}
  - {joint: hr_hip_ab, bus: can2, can_id: 1, limits: {q: [-0.8, 0.8], qd: 30, tau: 18}}
  - {joint: hr_hip_fe, bus: can2, can_id: 2, direction: -1, limits: {q: [-1.6, 1.6], qd: 30, tau: 18}}
  - {joint: hr_knee, bus: can2, can_id: 3, gear_ratio: 9.33, direction: -1, limits: {q: [-2.7, -0.4], qd: 20, tau: 28}}
  - {joint: hl_hip_ab, bus: can3, can_id: 1, direction: -1, limits: {q: [-0.8, 0.8], qd: 30, tau: 18}}
  - {joint: hl_hip_fe, bus: can3, can_id: 2, limits: {q: [-1.6, 1.6], qd: 30, tau: 18}}
  - {joint: hl_knee, bus: can3, can_id: 3, gear_ratio: 9.33, limits: {q: [-2.7, -0.4], qd: 20, tau: 28}}
