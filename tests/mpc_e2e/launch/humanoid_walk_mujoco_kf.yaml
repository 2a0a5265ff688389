description: "humanoid, mujoco, KF estimator, IHWBC + convex MPC on STATE: walk 0.3 m/s, turn 90 deg (tests/mpc_e2e/scripts/humanoid_walk.yaml)"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml, --mode, kf]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/mpc_e2e/scripts/humanoid_walk.yaml], role: scenario}
