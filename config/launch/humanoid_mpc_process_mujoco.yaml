description: "humanoid convex-MPC walking: MuJoCo (real time), KF estimator, IHWBC controller, the MPC (20 Hz, 6-D sole wrenches) in its own process rpc_mpc (MPC_REQUEST / MPC_PLAN, the MPC tick held until the plan, at most 10 ms); keys m mpc-start, w/s vx +-, a/d vy +-, q/e yaw rate +-, n mpc-stop, SPACE e-stop"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml, --mode, realtime]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml, --mode, kf]}
  - {name: rpc_mpc, exec: rpc_mpc, args: [--config, config/controller/humanoid.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml, --mpc-process, "true", --mpc-plan-timeout, "0.01"]}
