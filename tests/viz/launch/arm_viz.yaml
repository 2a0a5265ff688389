description: "viz test: the arm, MuJoCo lockstep paced at real time (--max-rtf 1), IHWBC on ground truth; a scenario that only watches (the page drives the hand)"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/arm_mujoco.yaml, --max-rtf, "1"]}
  - {name: controller, exec: controller, args: [--config, config/controller/arm.yaml, --input, ground_truth]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/viz/scripts/watch_arm.yaml], role: scenario}
