description: "humanoid on emulated hardware: motor_emulator (MuJoCo behind 25 MIT motors on 8 UDP CAN buses) + hw_bridge (real time) + estimator + controller; only the bridge differs from the sim launch"
processes:
  - name: motor_emulator
    exec: motor_emulator
    args: [--config, config/hw/humanoid_emulator.yaml]
  - name: hw_bridge
    exec: hw_bridge
    args: [--config, config/hw/humanoid.yaml, --mode, realtime]
  - name: estimator
    exec: estimator
    args: [--config, config/estimator/humanoid.yaml]
  - name: controller
    exec: controller
    args: [--config, config/controller/humanoid.yaml]
