# The 7-DoF arm with a gripper (fixed base): what every process agrees on
# (format: lib/robot/include/rpc/robot/robot_description.hpp).
name: arm
urdf: arm.urdf
base: fixed
servo_dt: 0.001
imu_frame: base_link   # no IMU on a fixed base: the root link stands for it
nominal_posture:
  joint2: 0.3
  joint4: -1.5
  joint6: 1.8
safety:            # the bridge policy (lib/bridge/include/rpc/bridge/bridge_policy.hpp), sim and hardware alike
  command_timeout: 0.05   # [s robot] a command older than this is lost
  hold_time: 0.0          # [s robot] then hold its positions this long before damping
  gain_ramp_time: 0.2     # [s robot] damping -> command gain ramp
  damping_kd: 2.0         # [N m s/rad] joint damping when no valid command applies
