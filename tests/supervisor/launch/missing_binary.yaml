processes:
  - name: alpha
    exec: rpc_heartbeat
  - name: ghost
    exec: no_such_binary_here
