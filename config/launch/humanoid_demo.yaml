description: "humanoid demo: MuJoCo (real time), KF estimator, DCM planner, IHWBC controller; keys 8 walk forward, 3 backward, 4/6 strafe, 7/9 turn, 5 step in place, 1 sway, 2 balance, SPACE e-stop"
# The servo path on CPU 1 under SCHED_FIFO (as root; RPC_NO_REALTIME=1 skips it), controller above
# estimator above bridge; the planner, console and viewer share CPU 0 at normal priority.
processes:
  - name: sim_bridge
    exec: sim_bridge
    args: [--config, config/sim/humanoid_mujoco.yaml, --mode, realtime]
    realtime: {priority: 80, cpus: "1"}
  - name: estimator
    exec: estimator
    args: [--config, config/estimator/humanoid.yaml]
    realtime: {priority: 85, cpus: "1"}
  - name: planner
    exec: planner
    args: [--config, config/planner/humanoid.yaml]
  - name: controller
    exec: controller
    args: [--config, config/controller/humanoid.yaml]
    realtime: {priority: 90, cpus: "1"}
