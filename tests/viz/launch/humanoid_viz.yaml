description: "viz test: humanoid, MuJoCo lockstep paced at real time (--max-rtf 1), KF estimator, DCM planner, IHWBC; a scenario that only watches (a fall fails the run)"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml, --max-rtf, "1"]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml]}
  - {name: planner, exec: planner, args: [--config, config/planner/humanoid.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/viz/scripts/watch.yaml], role: scenario}
