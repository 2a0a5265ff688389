description: "humanoid, MuJoCo, KF estimator, IHWBC on STATE, continuous walking: walk-velocity [0, 0.1, 0] (strafe left), walk-stop"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml, --mode, kf]}
  - {name: planner, exec: planner, args: [--config, config/planner/humanoid.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/walking/scripts/walk_velocity_strafe.yaml], role: scenario}
