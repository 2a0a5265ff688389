description: "faults: humanoid balancing in MuJoCo in real time (servo path SCHED_FIFO on CPU 1 when permitted), for the fuzz and flood runs; no restart policy: any crash fails the run"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml, --mode, realtime],
     realtime: {priority: 80, cpus: "1"}}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml],
     realtime: {priority: 85, cpus: "1"}}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml],
     realtime: {priority: 90, cpus: "1"}}
