description: a heartbeat restarted twice on failure, then the launch stops
processes:
  - name: alpha
    exec: rpc_heartbeat
  - name: beat
    exec: rpc_heartbeat
    restart: {policy: on-failure, max: 2, backoff: 0.05}
