description: "humanoid demo: MuJoCo (real time), KF estimator, DCM planner, IHWBC controller; keys 8 walk forward, 3 backward, 4/6 strafe, 7/9 turn, 5 step in place, 1 sway, 2 balance, SPACE e-stop"
processes:
  - name: sim_bridge
    exec: sim_bridge
    args: [--config, config/sim/humanoid_mujoco.yaml, --mode, realtime]
  - name: estimator
    exec: estimator
    args: [--config, config/estimator/humanoid.yaml]
  - name: planner
    exec: planner
    args: [--config, config/planner/humanoid.yaml]
  - name: controller
    exec: controller
    args: [--config, config/controller/humanoid.yaml]
