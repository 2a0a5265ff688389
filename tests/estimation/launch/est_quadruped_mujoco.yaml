description: estimator end-to-end (quadruped, mujoco, lockstep) - kf drives pd_hold, simple runs beside it
processes:
  - name: sim_bridge
    exec: sim_bridge
    args: [--config, config/sim/quadruped_mujoco.yaml]
  - name: estimator
    exec: estimator
    args: [--config, config/estimator/quadruped.yaml, --mode, kf]
  - name: estimator_simple
    exec: estimator
    args: [--config, config/estimator/quadruped.yaml, --mode, simple, --state-channel, STATE_SIMPLE]
  - name: pd_hold
    exec: rpc_pd_hold
    args: [--input, STATE, --kp, "60", --kd, "1", --exit-after-ticks, "10000"]
    role: scenario
