description: "humanoid, MuJoCo, IHWBC on ground truth, DCM walking: 2 x turn-left"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml]}
  - {name: planner, exec: planner, args: [--config, config/planner/humanoid.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml, --input, ground_truth]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/walking/scripts/turn.yaml], role: scenario}
