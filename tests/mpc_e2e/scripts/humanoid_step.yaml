# Humanoid MPC stepping in place (development), then mpc-stop.
duration: 8.0
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 2.0, operator: mpc-start}
  - {t: 6.0, operator: mpc-stop}
