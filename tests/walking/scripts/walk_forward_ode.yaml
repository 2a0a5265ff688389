# ODE: 2 x walk-forward = 10 footsteps.
duration: 11.5
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 1.5, operator: walk-forward}
  - {t: 6.5, operator: walk-forward}
