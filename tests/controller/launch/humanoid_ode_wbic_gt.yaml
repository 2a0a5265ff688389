description: humanoid, ODE, WBIC on ground truth, 30 s balance with pushes and sway
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_ode.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml, --input, ground_truth, --wbc, wbic]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/controller/scripts/balance_30s.yaml], role: scenario}
