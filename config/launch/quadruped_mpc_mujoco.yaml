description: "quadruped convex-MPC trot: MuJoCo (real time), KF estimator, WBIC controller running the MPC (33 Hz) in its tick; keys m mpc-start, w/s vx +-, a/d vy +-, q/e yaw rate +-, n mpc-stop, SPACE e-stop"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/quadruped_mujoco.yaml, --mode, realtime]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/quadruped.yaml, --mode, kf]}
  - {name: controller, exec: controller, args: [--config, config/controller/quadruped.yaml]}
