description: quadruped in ode (real time), estimator, whole-body controller
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/quadruped_ode.yaml, --mode, realtime]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/quadruped.yaml]}
  - {name: controller, exec: controller, args: [--config, config/controller/quadruped.yaml]}
