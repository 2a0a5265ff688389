description: estimator end-to-end (humanoid, mujoco, lockstep) - kf drives pd_hold, simple and cheater run beside it
processes:
  - name: sim_bridge
    exec: sim_bridge
    args: [--config, config/sim/humanoid_mujoco.yaml]
  - name: estimator
    exec: estimator
    args: [--config, config/estimator/humanoid.yaml, --mode, kf]
  - name: estimator_simple
    exec: estimator
    args: [--config, config/estimator/humanoid.yaml, --mode, simple, --state-channel, STATE_SIMPLE]
  - name: estimator_cheater
    exec: estimator
    args: [--config, config/estimator/humanoid.yaml, --mode, cheater, --state-channel, STATE_CHEATER]
  - name: pd_hold
    exec: rpc_pd_hold
    args: [--input, STATE, --kp, "2000", --kd, "10", --exit-after-ticks, "10000"]
    role: scenario
