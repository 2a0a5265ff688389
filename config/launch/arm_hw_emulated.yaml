description: "arm on emulated hardware: motor_emulator (MuJoCo behind 8 MIT motors, UDP CAN) + hw_bridge (real time) + PD hold"
processes:
  - name: motor_emulator
    exec: motor_emulator
    args: [--config, config/hw/arm_emulator.yaml]
  - name: hw_bridge
    exec: hw_bridge
    args: [--config, config/hw/arm.yaml, --mode, realtime]
  - name: pd_hold
    exec: rpc_pd_hold
    args: [--input, SENSORS, --kp, "300", --kd, "5"]
