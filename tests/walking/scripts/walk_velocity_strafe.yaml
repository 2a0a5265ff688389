# Continuous walking (issue 17): walk-velocity [0, 0.1, 0] (strafe left) from 2 s, walk-stop at 8 s.
duration: 11.0
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 2.0, operator: walk-velocity, values: [0.0, 0.1, 0.0]}
  - {t: 8.0, operator: walk-stop}
