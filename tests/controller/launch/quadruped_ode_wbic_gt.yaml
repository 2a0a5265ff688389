description: quadruped, ode, WBIC on ground truth, 10 s balance with a push
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/quadruped_ode.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/quadruped.yaml, --input, ground_truth]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/controller/scripts/quadruped_10s.yaml], role: scenario}
