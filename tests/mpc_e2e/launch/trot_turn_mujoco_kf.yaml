description: "quadruped, mujoco, KF estimator, WBIC + convex MPC on STATE: trot turn (tests/mpc_e2e/scripts/trot_turn.yaml)"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/quadruped_mujoco.yaml]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/quadruped.yaml, --mode, kf]}
  - {name: controller, exec: controller, args: [--config, config/controller/quadruped.yaml]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/mpc_e2e/scripts/trot_turn.yaml], role: scenario}
