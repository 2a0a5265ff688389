# Trot forward at 0.5 m/s and take a 30 N x 0.2 s lateral push at the trunk at 8 s.
duration: 14.0
min_base_height: 0.15
max_other_contacts: 0
events:
  - {t: 2.0, operator: mpc-start}
  - {t: 3.0, operator: mpc-velocity, values: [0.5, 0, 0]}
  - {t: 8.0, push: {body: trunk, force: [0, 30, 0], duration: 0.2}}
  - {t: 12.0, operator: mpc-stop}
