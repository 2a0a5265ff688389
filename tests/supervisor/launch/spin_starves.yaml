processes:
  - {name: alpha, exec: rpc_heartbeat, realtime: {priority: 80, cpus: "1", wait: spin}}
  - {name: beta, exec: rpc_heartbeat, realtime: {priority: 70, cpus: "0,1"}}
