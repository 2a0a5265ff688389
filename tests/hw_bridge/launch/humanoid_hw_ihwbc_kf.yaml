description: humanoid on emulated hardware (motor_emulator + hw_bridge lockstep over UDP CAN), KF estimator, IHWBC controller, 10 s balance with a push and sway
processes:
  - {name: motor_emulator, exec: motor_emulator, args: [--config, config/hw/humanoid_emulator.yaml, --udp-port-base, "47600"]}
  - {name: hw_bridge, exec: hw_bridge, args: [--config, config/hw/humanoid.yaml, --udp-port-base, "47600"]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/hw_bridge/scripts/balance_10s.yaml], role: scenario}
