# Humanoid MPC walk: 0.3 m/s forward for ~8 s (measured over [5, 11] s), then a 90 deg left
# turn at [0.2, 0, 0.4] for 4 s (measured over [12, 15] s), then mpc-stop.
duration: 18.0
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 2.0, operator: mpc-start}
  - {t: 3.0, operator: mpc-velocity, values: [0.3, 0, 0]}
  - {t: 11.0, operator: mpc-velocity, values: [0.2, 0, 0.4]}
  - {t: 15.0, operator: mpc-stop}
