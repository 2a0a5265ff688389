description: "humanoid in MuJoCo, real time; held by the PD-hold controller until the whole-body controller lands"
processes:
  - name: sim_bridge
    exec: sim_bridge
    args: [--config, config/sim/humanoid_mujoco.yaml, --mode, realtime]
  - name: pd_hold
    exec: rpc_pd_hold
    args: [--kp, "2000", --kd, "10"]
