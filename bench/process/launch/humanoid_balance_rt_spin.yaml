description: "bench: humanoid_balance_rt with the servo CPU spinning between ticks (wait: spin) instead of idling"
# humanoid_balance_rt (same processes, priorities and CPUs) but the bridge busy-waits for its next
# tick instead of sleeping: CPU 1 never idles (no halted vCPU to wake for the next tick), and it is
# the servo path's alone. The estimator and the controller sleep in poll and preempt the spinning
# bridge when a message comes (higher priorities, which the launch file check requires). In
# process (--in-process) the one servo thread spins. The supervisor, the logger and the processes
# without cpus keep to CPU 0 (the reference echo is pinned there by bench_process).
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml, --mode, realtime],
     realtime: {priority: 80, cpus: "1", wait: spin}}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml],
     realtime: {priority: 85, cpus: "1"}}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml],
     realtime: {priority: 90, cpus: "1"}}
