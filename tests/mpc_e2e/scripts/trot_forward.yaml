# Stand up, mpc-start at 2 s, 0.5 m/s forward from 3 s (ramp 0.5 s), measured over [5, 15] s,
# mpc-stop at 15 s, stand to 17 s.
duration: 17.5
min_base_height: 0.15
max_other_contacts: 0
events:
  - {t: 2.0, operator: mpc-start}
  - {t: 3.0, operator: mpc-velocity, values: [0.5, 0, 0]}
  - {t: 15.0, operator: mpc-stop}
