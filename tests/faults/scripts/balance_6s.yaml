# 6 s of balance with a push (two-host run).
duration: 6
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 3.0, push: {body: pelvis, force: [0, 40, 0], duration: 0.2}}
