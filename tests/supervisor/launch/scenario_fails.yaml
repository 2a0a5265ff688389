processes:
  - name: alpha
    exec: rpc_heartbeat
  - name: check
    exec: rpc_heartbeat
    args: [--exit-after, "0.5", --exit-code, "4"]
    role: scenario
