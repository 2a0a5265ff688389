processes:
  - {name: alpha, exec: rpc_heartbeat, realtime: {priority: 80, wait: spin}}
