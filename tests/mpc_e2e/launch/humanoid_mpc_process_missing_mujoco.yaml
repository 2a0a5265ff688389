description: "humanoid, mujoco, KF estimator, controller with mpc.process but no rpc_mpc: the MPC requests time out, mpc-stop into Balance (tests/mpc_e2e/scripts/humanoid_mpc_process_missing.yaml)"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml, --mode, kf]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml, --mpc-process, "true"]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/mpc_e2e/scripts/humanoid_mpc_process_missing.yaml], role: scenario}
