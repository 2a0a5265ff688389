description: "humanoid, MuJoCo terrain scene (5 deg ramp up and down, 2 cm step up and down), KF, WBIC on STATE: walk-velocity 0.2 m/s over it, walk-stop"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, tests/walking/config/humanoid_mujoco_terrain.yaml]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml, --mode, kf]}
  - {name: planner, exec: planner, args: [--config, config/planner/humanoid.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml, --wbc, wbic]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/walking/scripts/walk_terrain.yaml], role: scenario}
