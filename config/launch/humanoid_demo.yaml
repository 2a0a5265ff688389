description: "humanoid demo: MuJoCo (real time), KF estimator, IHWBC controller; keys: 1 sway, 2 balance (walking keys answer 'not connected' until the planner lands)"
processes:
  - name: sim_bridge
    exec: sim_bridge
    args: [--config, config/sim/humanoid_mujoco.yaml, --mode, realtime]
  - name: estimator
    exec: estimator
    args: [--config, config/estimator/humanoid.yaml]
  - name: controller
    exec: controller
    args: [--config, config/controller/humanoid.yaml]
