duration: 30
min_base_height: 0.45
max_other_contacts: 0
events:
  - {t: 10.0, push: {body: pelvis, force: [0, 50, 0], duration: 0.2}}
  - {t: 15.0, push: {body: pelvis, force: [0, -50, 0], duration: 0.2}}
  - {t: 20.0, operator: sway}
