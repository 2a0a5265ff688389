description: estimator end-to-end (humanoid, mujoco_noise, lockstep) - kf drives pd_hold, simple runs beside it
processes:
  - name: sim_bridge
    exec: sim_bridge
    args: [--config, tests/estimation/config/humanoid_mujoco_noise.yaml]
  - name: estimator
    exec: estimator
    args: [--config, config/estimator/humanoid.yaml, --mode, kf]
  - name: estimator_simple
    exec: estimator
    args: [--config, config/estimator/humanoid.yaml, --mode, simple, --state-channel, STATE_SIMPLE]
  - name: pd_hold
    exec: rpc_pd_hold
    args: [--input, STATE, --kp, "2000", --kd, "10", --exit-after-ticks, "10000"]
    role: scenario
