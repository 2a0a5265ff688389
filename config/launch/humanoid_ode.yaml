description: humanoid in ode (real time), estimator, whole-body controller
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_ode.yaml, --mode, realtime]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml]}
