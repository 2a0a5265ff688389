description: "faults: humanoid walking in MuJoCo (lockstep, KF, DCM planner, IHWBC); estimator, controller and planner restarted on failure or hang"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml]}
  - name: estimator
    exec: estimator
    args: [--config, config/estimator/humanoid.yaml]
    restart: {policy: on-failure, max: 3, backoff: 0.05}
    liveness: {timeout: 0.5, on_hang: restart}
  - name: planner
    exec: planner
    args: [--config, config/planner/humanoid.yaml]
    restart: {policy: on-failure, max: 3, backoff: 0.05}
  - name: controller
    exec: controller
    args: [--config, config/controller/humanoid.yaml]
    restart: {policy: on-failure, max: 3, backoff: 0.05}
    liveness: {timeout: 0.5, on_hang: restart}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/faults/scripts/walk_10s.yaml], role: scenario}
