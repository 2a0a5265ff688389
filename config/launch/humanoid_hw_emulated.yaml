description: "humanoid on emulated hardware: motor_emulator (MuJoCo behind 25 MIT motors on 8 UDP CAN buses) + hw_bridge + KF estimator + IHWBC controller; only the bridge differs from humanoid_mujoco. Lockstep: on this shared 2-core host real time starves the emulator into (correct) silent-motor faults; add --mode realtime to hw_bridge on a quiet machine"
processes:
  - name: motor_emulator
    exec: motor_emulator
    args: [--config, config/hw/humanoid_emulator.yaml]
  - name: hw_bridge
    exec: hw_bridge
    args: [--config, config/hw/humanoid.yaml]
  - name: estimator
    exec: estimator
    args: [--config, config/estimator/humanoid.yaml]
  - name: controller
    exec: controller
    args: [--config, config/controller/humanoid.yaml]
