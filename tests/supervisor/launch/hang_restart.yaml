description: a heartbeat that is killed and restarted when it hangs
processes:
  - name: alpha
    exec: rpc_heartbeat
  - name: beat
    exec: rpc_heartbeat
    liveness: {timeout: 0.15, on_hang: restart}
    restart: {policy: on-failure, max: 3, backoff: 0.05}
