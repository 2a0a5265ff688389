description: "quadruped, mujoco, KF estimator, WBIC + convex MPC in its own process (rpc_mpc, MPC_REQUEST / MPC_PLAN handshake): trot forward (tests/mpc_e2e/scripts/trot_forward.yaml)"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/quadruped_mujoco.yaml]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/quadruped.yaml, --mode, kf]}
  - {name: rpc_mpc, exec: rpc_mpc, args: [--config, config/controller/quadruped.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/quadruped.yaml, --mpc-process, "true"]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/mpc_e2e/scripts/trot_forward.yaml], role: scenario}
