description: "faults, two hosts: the control side (KF estimator, IHWBC controller, scenario) talking to the robot side over a veth pair (LCM ttl=1)"
processes:
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/faults/scripts/balance_6s.yaml], role: scenario}
