duration: 10
min_base_height: 0.18
max_other_contacts: 0
events:
  - {t: 5.0, push: {body: trunk, force: [0, 15, 0], duration: 0.2}}
