description: sim_bridge (humanoid, MuJoCo, lockstep) against a PD-hold controller for 1000 ticks
processes:
  - name: sim_bridge
    exec: sim_bridge
    args: [--config, config/sim/humanoid_mujoco.yaml]
  - name: pd_hold
    exec: rpc_pd_hold
    args: [--kp, "400", --kd, "8", --exit-after-ticks, "1000"]
    role: scenario
