description: humanoid, MuJoCo, IHWBC; a push, a stiffer CoM task over GAINS, the same push
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml, --input, ground_truth]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/controller/scripts/gains_humanoid.yaml], role: scenario}
