# humanoid on emulated hardware: stand 10 s (robot time) with one lateral push and a sway command
duration: 10
wall_timeout: 120
min_base_height: 0.45
max_other_contacts: 0
events:
  - {t: 4.0, push: {body: pelvis, force: [0, 50, 0], duration: 0.2}}
  - {t: 6.0, operator: sway}
