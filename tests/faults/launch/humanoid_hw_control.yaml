description: "faults: hw_bridge + KF estimator + IHWBC controller against a motor_emulator started outside the launch (the motors outlive the supervisor, as real ones do)"
processes:
  - {name: hw_bridge, exec: hw_bridge, args: [--config, config/hw/humanoid.yaml, --udp-port-base, "47900"]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml]}
