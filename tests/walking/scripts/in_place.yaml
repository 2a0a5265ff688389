# One step-in-place plan of 20 footsteps.
duration: 17.5
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 1.5, operator: step-in-place}
