description: "humanoid, ODE, IHWBC on ground truth, DCM walking: 10 steps forward"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_ode.yaml]}
  - {name: planner, exec: planner, args: [--config, config/planner/humanoid.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml, --input, ground_truth]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/walking/scripts/walk_forward_ode.yaml], role: scenario}
