description: "humanoid, MuJoCo with an unmodelled 2 kg payload in the right hand, KF, IHWBC on STATE: 4 x walk-forward, the hand held at a torso-frame pose"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, tests/walking/config/humanoid_mujoco_payload.yaml]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml, --mode, kf]}
  - {name: planner, exec: planner, args: [--config, config/planner/humanoid.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/walking/scripts/walk_forward.yaml], role: scenario}
