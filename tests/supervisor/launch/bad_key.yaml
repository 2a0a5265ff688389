processes:
  - name: alpha
    exce: rpc_heartbeat
