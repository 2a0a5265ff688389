# Continuous walking (issue 17): the velocity changes every 2 s while walking (forward, strafe
# left, a left curve, a right curve with a lateral component, backward), a 40 N x 0.2 s lateral
# push mid-walk, then walk-stop.
duration: 17.0
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 2.0, operator: walk-velocity, values: [0.2, 0.0, 0.0]}
  - {t: 4.0, operator: walk-velocity, values: [0.0, 0.1, 0.0]}
  - {t: 6.0, operator: walk-velocity, values: [0.1, 0.0, 0.3]}
  - {t: 7.0, push: {body: pelvis, force: [0, 40, 0], duration: 0.2}}
  - {t: 8.0, operator: walk-velocity, values: [0.15, -0.05, -0.2]}
  - {t: 10.0, operator: walk-velocity, values: [-0.1, 0.0, 0.0]}
  - {t: 12.0, operator: walk-stop}
