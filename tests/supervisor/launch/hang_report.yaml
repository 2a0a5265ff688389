description: a heartbeat under a tight liveness timeout that only reports a hang
processes:
  - name: alpha
    exec: rpc_heartbeat
  - name: beat
    exec: rpc_heartbeat
    liveness: {timeout: 0.15, on_hang: report}
