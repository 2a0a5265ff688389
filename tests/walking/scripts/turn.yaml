# 2 x turn-left (45 deg each).
duration: 11.5
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 1.5, operator: turn-left}
  - {t: 6.5, operator: turn-left}
