# estimator: quadruped (format: lib/estimation/include/rpc/estimation/estimator_config.hpp,
# equations and tuning: docs/estimator.md)
robot: quadruped               # the robot file: URDF, IMU, feet, servo_dt, gravity, com_height
mode: kf                      # kf | simple | cheater
initial_base_xy: [0, 0]
contact:
  force_on: 8.0               # [N] (robot weight ~ 90 N)
  force_off: 3.0
  source: force
simple:
  velocity_filter: lowpass
  cutoff_hz: 40.0
  window: 20
kf:
  accel_std: 2.0
  foot_stance_std: 0.002
  foot_swing_std: 2.0
  kin_pos_std: 0.003
  kin_vel_std: 0.05
  swing_meas_factor: 1000.0
  init_pos_std: 0.01
  init_vel_std: 0.1
