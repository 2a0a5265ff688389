# hw_bridge: humanoid, 25 motors on 8 CAN buses (<= 4 motors per bus: a classic 1 Mbit/s bus
# carries ~3-4 MIT motors, command + reply, per 1 ms tick; see docs/performance.md). The passive
# rolling-knee proximal joints are no motors and read their distal driver (the couplings of
# config/robots/humanoid/robot.yaml).
# Format: hw_bridge/include/rpc/hw_bridge/hw_config.hpp; motors/safety:
# lib/can/include/rpc/can/bridge_config_loader.hpp. Generated from the URDF limits:
# limits.q = URDF range, limits.tau = URDF effort, limits.qd (fault threshold) = 1.5 x URDF velocity;
# encoding ranges cover gear x those (v: +-100 rad/s at gear 6, +-150 at the knee's 9.33).
# Gears: 6 (hips, ankles, shoulders, elbows), 9.33 (knees, reversed), 1 (neck, wrists); right roll
# joints and elbows reversed; l_hip_yaw and r_shoulder_pitch with an encoder offset.
# Buses can0..can3 (legs) reply in the 8-byte form (temperature, error code), can4..can7 in 6 bytes.
robot: humanoid
bridge: {mode: lockstep, lockstep_timeout: 2.0}
reply_wait: 0.0005
lockstep_reply_wait: 0.1
startup_timeout: 5.0
imu: {source: lcm, channel: IMU, timeout: 0.1, stale_action: fault}
foot_force: {source: lcm, channel: FOOT_WRENCH, timeout: 0.1}   # foot F/T sensors (the emulator plays them)
transport: udp
socketcan: {can0: can0, can1: can1, can2: can2, can3: can3, can4: can4, can5: can5, can6: can6, can7: can7}
udp: {host: 127.0.0.1, port_base: 47200}
safety:
  max_missed_replies: 3
  command_timeout: 0.05
  position_margin: 0.1
  fault_on_motor_error: true
buses:
  - {name: can0, reply_can_id: 0, reply_length: 8}
  - {name: can1, reply_can_id: 0, reply_length: 8}
  - {name: can2, reply_can_id: 0, reply_length: 8}
  - {name: can3, reply_can_id: 0, reply_length: 8}
  - {name: can4, reply_can_id: 0, reply_length: 6}
  - {name: can5, reply_can_id: 0, reply_length: 6}
  - {name: can6, reply_can_id: 0, reply_length: 6}
  - {name: can7, reply_can_id: 0, reply_length: 6}
motor_defaults:
  gear_ratio: 6.0
  ranges: {p: [-12.5, 12.5], v: [-100, 100], kp_max: 500, kd_max: 5, t: [-18, 18]}
motors:
  - {joint: l_hip_yaw, bus: can0, can_id: 1, offset: 0.25, damping_kd: 5.0, limits: {q: [-0.8, 0.8], qd: 15, tau: 60}}
  - {joint: l_hip_roll, bus: can0, can_id: 2, damping_kd: 5.0, limits: {q: [-0.4, 0.8], qd: 15, tau: 100}}
  - {joint: l_hip_pitch, bus: can0, can_id: 3, damping_kd: 5.0, limits: {q: [-2, 0.8], qd: 15, tau: 100}}
  - {joint: l_knee_distal, bus: can1, can_id: 1, direction: -1, gear_ratio: 9.33, damping_kd: 5.0, ranges: {p: [-12.5, 12.5], v: [-150, 150], kp_max: 500, kd_max: 5, t: [-18, 18]}, limits: {q: [0, 1.2], qd: 15, tau: 150}}
  - {joint: l_ankle_pitch, bus: can1, can_id: 2, damping_kd: 5.0, limits: {q: [-1, 1], qd: 15, tau: 60}}
  - {joint: l_ankle_roll, bus: can1, can_id: 3, damping_kd: 5.0, limits: {q: [-0.5, 0.5], qd: 15, tau: 40}}
  - {joint: r_hip_yaw, bus: can2, can_id: 1, damping_kd: 5.0, limits: {q: [-0.8, 0.8], qd: 15, tau: 60}}
  - {joint: r_hip_roll, bus: can2, can_id: 2, direction: -1, damping_kd: 5.0, limits: {q: [-0.8, 0.4], qd: 15, tau: 100}}
  - {joint: r_hip_pitch, bus: can2, can_id: 3, damping_kd: 5.0, limits: {q: [-2, 0.8], qd: 15, tau: 100}}
  - {joint: r_knee_distal, bus: can3, can_id: 1, direction: -1, gear_ratio: 9.33, damping_kd: 5.0, ranges: {p: [-12.5, 12.5], v: [-150, 150], kp_max: 500, kd_max: 5, t: [-18, 18]}, limits: {q: [0, 1.2], qd: 15, tau: 150}}
  - {joint: r_ankle_pitch, bus: can3, can_id: 2, damping_kd: 5.0, limits: {q: [-1, 1], qd: 15, tau: 60}}
  - {joint: r_ankle_roll, bus: can3, can_id: 3, direction: -1, damping_kd: 5.0, limits: {q: [-0.5, 0.5], qd: 15, tau: 40}}
  - {joint: neck_pitch, bus: can4, can_id: 1, gear_ratio: 1.0, damping_kd: 0.5, ranges: {p: [-12.5, 12.5], v: [-50, 50], kp_max: 2500, kd_max: 20, t: [-18, 18]}, limits: {q: [-0.8, 0.8], qd: 9, tau: 10}}
  - {joint: l_shoulder_pitch, bus: can4, can_id: 2, damping_kd: 2.0, limits: {q: [-2.5, 2.5], qd: 12, tau: 30}}
  - {joint: l_shoulder_roll, bus: can4, can_id: 3, damping_kd: 2.0, limits: {q: [-0.3, 2], qd: 12, tau: 30}}
  - {joint: l_shoulder_yaw, bus: can4, can_id: 4, damping_kd: 2.0, limits: {q: [-1.5, 1.5], qd: 12, tau: 20}}
  - {joint: l_elbow, bus: can5, can_id: 1, direction: -1, damping_kd: 2.0, limits: {q: [-2.2, 0], qd: 12, tau: 20}}
  - {joint: l_wrist_yaw, bus: can5, can_id: 2, gear_ratio: 1.0, damping_kd: 0.5, ranges: {p: [-12.5, 12.5], v: [-50, 50], kp_max: 2500, kd_max: 20, t: [-18, 18]}, limits: {q: [-1.5, 1.5], qd: 15, tau: 5}}
  - {joint: l_wrist_pitch, bus: can5, can_id: 3, gear_ratio: 1.0, damping_kd: 0.5, ranges: {p: [-12.5, 12.5], v: [-50, 50], kp_max: 2500, kd_max: 20, t: [-18, 18]}, limits: {q: [-1.2, 1.2], qd: 15, tau: 5}}
  - {joint: r_shoulder_pitch, bus: can6, can_id: 1, offset: 0.25, damping_kd: 2.0, limits: {q: [-2.5, 2.5], qd: 12, tau: 30}}
  - {joint: r_shoulder_roll, bus: can6, can_id: 2, direction: -1, damping_kd: 2.0, limits: {q: [-2, 0.3], qd: 12, tau: 30}}
  - {joint: r_shoulder_yaw, bus: can6, can_id: 3, damping_kd: 2.0, limits: {q: [-1.5, 1.5], qd: 12, tau: 20}}
  - {joint: r_elbow, bus: can7, can_id: 1, direction: -1, damping_kd: 2.0, limits: {q: [-2.2, 0], qd: 12, tau: 20}}
  - {joint: r_wrist_yaw, bus: can7, can_id: 2, gear_ratio: 1.0, damping_kd: 0.5, ranges: {p: [-12.5, 12.5], v: [-50, 50], kp_max: 2500, kd_max: 20, t: [-18, 18]}, limits: {q: [-1.5, 1.5], qd: 15, tau: 5}}
  - {joint: r_wrist_pitch, bus: can7, can_id: 3, gear_ratio: 1.0, damping_kd: 0.5, ranges: {p: [-12.5, 12.5], v: [-50, 50], kp_max: 2500, kd_max: 20, t: [-18, 18]}, limits: {q: [-1.2, 1.2], qd: 15, tau: 5}}
