# The quadruped (Mini-Cheetah scale): what every process agrees on
# (format: lib/robot/include/rpc/robot/robot_description.hpp).
name: quadruped
urdf: quadruped.urdf
base: floating
servo_dt: 0.001
imu_frame: imu
torso_frame: trunk
feet:   # point feet: the foot frame is the centre of a 0.02 m sphere
  - {name: fl_foot, frame: fl_foot, type: point, ground_height: 0.02}
  - {name: fr_foot, frame: fr_foot, type: point, ground_height: 0.02}
  - {name: hl_foot, frame: hl_foot, type: point, ground_height: 0.02}
  - {name: hr_foot, frame: hr_foot, type: point, ground_height: 0.02}
nominal_posture:
  fl_hip_flex: 0.8
  fr_hip_flex: 0.8
  hl_hip_flex: 0.8
  hr_hip_flex: 0.8
  fl_knee: -1.6
  fr_knee: -1.6
  hl_knee: -1.6
  hr_knee: -1.6
com_height: 0.26   # [m] standing CoM height (measured 0.256)
safety:            # the bridge policy (lib/bridge/include/rpc/bridge/bridge_policy.hpp), sim and hardware alike
  command_timeout: 0.05   # [s robot] a command older than this is lost
  hold_time: 0.5          # [s robot] then hold its positions this long before damping (a restarted
                          # controller or estimator takes over from the hold)
  gain_ramp_time: 0.2     # [s robot] damping -> command gain ramp
  damping_kd: 0.5         # [N m s/rad] joint damping when no valid command applies
