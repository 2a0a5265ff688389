description: "faults, two hosts: the robot side (motor_emulator + hw_bridge lockstep over UDP CAN); the control side runs in another network namespace"
processes:
  - {name: motor_emulator, exec: motor_emulator, args: [--config, config/hw/humanoid_emulator.yaml, --udp-port-base, "47700"]}
  - {name: hw_bridge, exec: hw_bridge, args: [--config, config/hw/humanoid.yaml, --udp-port-base, "47700"]}
