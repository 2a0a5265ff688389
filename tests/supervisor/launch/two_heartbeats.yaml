description: two real processes for the supervisor tests
processes:
  - name: alpha
    exec: rpc_heartbeat
  - name: beta
    exec: rpc_heartbeat
