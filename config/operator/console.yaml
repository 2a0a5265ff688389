# operator console and rpc_send (format: operator_console/include/rpc/operator_console/console_config.hpp)
# Bounds for `set <task>.<kp|kd|weight> <values> [ramp <s>]`: a value outside
# [min, max] refuses the whole line; nothing is published.
gains:
  kp: {min: 0, max: 5000}
  kd: {min: 0, max: 500}
  weight: {min: 0, max: 10000}
  max_values: 6          # per task (a 6-D task at most); one value applies to all dimensions
  max_ramp_time: 10.0    # [s]
  tasks: []              # allowed task names; empty: any name (the controller checks it)
# Increment carried by mpc-*-up / mpc-*-down (OPERATOR values = [dvx, dvy, dyaw]).
mpc_step:
  vx: 0.05               # [m/s]
  vy: 0.05               # [m/s]
  yaw_rate: 0.1          # [rad/s]
stale_after: 1.0         # [s] a process whose last PROCESS_STATUS is older is shown STALE
ack_timeout: 2.0         # [s] rpc_send --wait-ack default
