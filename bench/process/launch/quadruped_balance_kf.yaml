description: "bench: quadruped, MuJoCo lockstep, KF estimator, WBIC on STATE, 10 s balance with a push"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/quadruped_mujoco.yaml]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/quadruped.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/quadruped.yaml]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/controller/scripts/quadruped_10s.yaml], role: scenario}
