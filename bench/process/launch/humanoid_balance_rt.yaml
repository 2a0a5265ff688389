description: "bench: humanoid, MuJoCo in real time at 1 kHz, KF estimator, IHWBC; the servo path on CPU 1 under SCHED_FIFO"
# The servo path shares CPU 1: the controller above the estimator above the bridge, so a tick's
# messages preempt the physics step of the bridge rather than wait for it. Everything else
# (the logger, the supervisor, the echo reference) stays on the other CPU.
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml, --mode, realtime],
     realtime: {priority: 80, cpus: "1"}}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml],
     realtime: {priority: 85, cpus: "1"}}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml],
     realtime: {priority: 90, cpus: "1"}}
