# Trot turning at 0.5 rad/s on the spot, measured over [5, 15] s, then mpc-stop.
duration: 17.5
min_base_height: 0.15
max_other_contacts: 0
events:
  - {t: 2.0, operator: mpc-start}
  - {t: 3.0, operator: mpc-velocity, values: [0, 0, 0.5]}
  - {t: 15.0, operator: mpc-stop}
