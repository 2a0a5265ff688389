description: "humanoid convex-MPC walking: ODE (real time), KF estimator, IHWBC controller running the MPC (20 Hz, 6-D sole wrenches) in its tick; keys m mpc-start, w/s vx +-, a/d vy +-, q/e yaw rate +-, n mpc-stop, SPACE e-stop"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_ode.yaml, --mode, realtime]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml, --mode, kf]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml]}
