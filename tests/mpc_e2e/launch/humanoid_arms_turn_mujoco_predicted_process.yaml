description: "humanoid, mujoco, KF estimator, IHWBC + convex MPC, inertia predicted, the MPC in its own process (rpc_mpc --mpc-inertia predicted: the joint plan in MPC_REQUEST): walk 0.3 m/s, turn 0.5 rad/s, arms swinging out and back (tests/mpc_e2e/scripts/humanoid_arms_turn.yaml)"
processes:
  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml]}
  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml, --mode, kf]}
  - {name: rpc_mpc, exec: rpc_mpc, args: [--config, config/controller/humanoid.yaml, --mpc-inertia, predicted]}
  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml, --mpc-inertia, predicted, --mpc-process, "true"]}
  - {name: scenario, exec: rpc_scenario, args: [--script, tests/mpc_e2e/scripts/humanoid_arms_turn.yaml], role: scenario}
