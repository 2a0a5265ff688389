# Continuous walking (issue 17): walk-velocity 0.2 m/s forward for 10 s, then walk-stop.
duration: 17.0
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 2.0, operator: walk-velocity, values: [0.2, 0.0, 0.0]}
  - {t: 12.0, operator: walk-stop}
