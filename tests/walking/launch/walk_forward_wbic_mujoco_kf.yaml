description: "humanoid, MuJoCo, KF estimator, WBIC on STATE, DCM walking: 4 x walk-forward, hand held in the torso frame"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml, --mode, kf]}
  - {name: planner, exec: planner, args: [--config, config/planner/humanoid.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml, --wbc, wbic]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/walking/scripts/walk_forward.yaml], role: scenario}
