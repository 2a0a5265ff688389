description: "faults: humanoid balancing in MuJoCo in real time; estimator and controller restarted on failure or hang (bridge holds meanwhile)"
processes:
  - name: sim_bridge
    exec: sim_bridge
    args: [--config, config/sim/humanoid_mujoco.yaml, --mode, realtime]
    liveness: {timeout: 0.15, on_hang: report}   # the robot: reported, never restarted
  - name: estimator
    exec: estimator
    args: [--config, config/estimator/humanoid.yaml]
    restart: {policy: on-failure, max: 3, backoff: 0.05}
    liveness: {timeout: 0.15, on_hang: restart}
  - name: controller
    exec: controller
    args: [--config, config/controller/humanoid.yaml]
    restart: {policy: on-failure, max: 3, backoff: 0.05}
    liveness: {timeout: 0.15, on_hang: restart}
