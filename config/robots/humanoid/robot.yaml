# The humanoid: what every process agrees on (format: lib/robot/include/rpc/robot/robot_description.hpp).
# DRACO-3-like, 27 joints (25 actuated + the 2 passive proximal rolling-knee joints).
name: humanoid
urdf: humanoid.urdf
base: floating
servo_dt: 0.001
imu_frame: imu
torso_frame: torso
feet:
  - {name: l_foot, frame: l_foot_contact, side: left, type: surface, half_length: 0.08, half_width: 0.04}
  - {name: r_foot, frame: r_foot_contact, side: right, type: surface, half_length: 0.08, half_width: 0.04}
couplings:   # rolling knee: the proximal joint follows the distal one 1:1
  - {joint: l_knee_proximal, master: l_knee_distal}
  - {joint: r_knee_proximal, master: r_knee_distal}
nominal_posture:
  l_hip_pitch: -0.35
  l_knee_distal: 0.35
  l_ankle_pitch: -0.35
  r_hip_pitch: -0.35
  r_knee_distal: 0.35
  r_ankle_pitch: -0.35
  l_shoulder_roll: 0.15
  r_shoulder_roll: -0.15
  l_elbow: -0.6
  r_elbow: -0.6
com_height: 0.69   # [m] commanded standing CoM height over the soles (LIPM / DCM height everywhere)
safety:            # the bridge policy (lib/bridge/include/rpc/bridge/bridge_policy.hpp), sim and hardware alike
  command_timeout: 0.05   # [s robot] a command older than this is lost
  hold_time: 0.5          # [s robot] then hold its positions this long before damping (a restarted
                          # controller or estimator takes over from the hold)
  gain_ramp_time: 0.2     # [s robot] damping -> command gain ramp
  damping_kd: 3.0         # [N m s/rad] joint damping when no valid command applies
