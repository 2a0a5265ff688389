# 2 x strafe-left then 2 x strafe-right (0.2 m each).
duration: 21.5
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 1.5, operator: strafe-left}
  - {t: 6.5, operator: strafe-left}
  - {t: 11.5, operator: strafe-right}
  - {t: 16.5, operator: strafe-right}
