description: humanoid in mujoco (real time), estimator, whole-body controller
# Real-time placement (applied when the supervisor runs as root; RPC_NO_REALTIME=1 skips it): the
# servo path on CPU 1, controller above estimator above bridge, so a tick's messages preempt the
# bridge's physics step instead of waiting for it.
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml, --mode, realtime],
     realtime: {priority: 80, cpus: "1"}}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml], realtime: {priority: 85, cpus: "1"}}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml], realtime: {priority: 90, cpus: "1"}}
