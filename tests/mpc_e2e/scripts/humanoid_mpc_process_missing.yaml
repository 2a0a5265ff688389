# Humanoid with mpc.process but no rpc_mpc running: mpc-start, then a velocity command. The
# controller's MPC requests go unanswered (plan_timeout each), after max_misses it stops the MPC
# locomotion (feet down, Balance); the velocity command is refused; the robot keeps standing.
duration: 6.0
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 2.0, operator: mpc-start}
  - {t: 3.0, operator: mpc-velocity, values: [0.3, 0, 0]}
