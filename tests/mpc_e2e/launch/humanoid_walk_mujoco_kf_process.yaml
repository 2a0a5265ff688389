description: "humanoid, mujoco, KF estimator, IHWBC + convex MPC in its own process (rpc_mpc, MPC_REQUEST / MPC_PLAN handshake): walk 0.3 m/s, turn 90 deg (tests/mpc_e2e/scripts/humanoid_walk.yaml)"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml, --mode, kf]}
  - {name: rpc_mpc, exec: rpc_mpc, args: [--config, config/controller/humanoid.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml, --mpc-process, "true"]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/mpc_e2e/scripts/humanoid_walk.yaml], role: scenario}
