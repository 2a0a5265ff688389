description: arm, ODE, IHWBC, five end-effector targets over TELEOP
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/arm_ode.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/arm.yaml, --input, ground_truth]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/controller/scripts/arm_5_poses.yaml], role: scenario}
