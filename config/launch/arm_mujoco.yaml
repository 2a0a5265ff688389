description: arm in mujoco (real time), IHWBC controller on joint sensors (fixed base); send TELEOP targets
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/arm_mujoco.yaml, --mode, realtime]}
  - {name: controller, exec: controller, args: [--config, config/controller/arm.yaml, --input, ground_truth]}
