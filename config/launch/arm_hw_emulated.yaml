description: "arm on emulated hardware: motor_emulator (MuJoCo behind 8 MIT motors, UDP CAN) + hw_bridge (real time) + PD hold"
# Real-time placement (applied when the supervisor runs as root; RPC_NO_REALTIME=1 skips it):
# the servo path (bridge, PD hold) on CPU 1, the PD hold above the bridge so a tick's answer
# preempts the bridge's bookkeeping; the emulator (the "motors") on CPU 0 just below them.
processes:
  - name: motor_emulator
    exec: motor_emulator
    args: [--config, config/hw/arm_emulator.yaml]
    realtime: {priority: 79, cpus: "0"}
  - name: hw_bridge
    exec: hw_bridge
    args: [--config, config/hw/arm.yaml, --mode, realtime]
    realtime: {priority: 80, cpus: "1"}
  - name: pd_hold
    exec: rpc_pd_hold
    args: [--input, SENSORS, --kp, "300", --kd, "5"]
    realtime: {priority: 90, cpus: "1"}
