description: "faults: humanoid balancing through the emulated hardware (motor_emulator + hw_bridge, lockstep over UDP CAN, commands authenticated); estimator and controller restarted on failure or hang"
processes:
  - {name: motor_emulator, exec: motor_emulator, args: [--config, config/hw/humanoid_emulator.yaml, --udp-port-base, "47800"]}
  - {name: hw_bridge, exec: hw_bridge, args: [--config, config/hw/humanoid.yaml, --udp-port-base, "47800"]}
  - name: estimator
    exec: estimator
    args: [--config, config/estimator/humanoid.yaml]
    restart: {policy: on-failure, max: 3, backoff: 0.05}
    liveness: {timeout: 0.5, on_hang: restart}
  - name: controller
    exec: controller
    args: [--config, config/controller/humanoid.yaml]
    restart: {policy: on-failure, max: 3, backoff: 0.05}
    liveness: {timeout: 0.5, on_hang: restart}
