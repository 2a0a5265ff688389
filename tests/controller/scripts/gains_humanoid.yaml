# Same push before and after a stiffer CoM task is sent on GAINS.
duration: 12
min_base_height: 0.45
max_other_contacts: 0
events:
  - {t: 3.0, push: {body: pelvis, force: [0, 50, 0], duration: 0.2}}
  - {t: 6.0, gains: {task: com, field: kp, values: [400, 400, 400], ramp: 0.2}}
  - {t: 6.0, gains: {task: com, field: kd, values: [40, 40, 40], ramp: 0.2}}
  - {t: 9.0, push: {body: pelvis, force: [0, 50, 0], duration: 0.2}}
