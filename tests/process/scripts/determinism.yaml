# Every kind of scripted event in one short walk: a hand target, a gain change, a walk command
# and a push; each names the robot time it takes effect at (tests/process/test_determinism.cpp).
duration: 5.0
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 0.8, teleop: {frame: r_hand_contact, reference: torso, pos: [0.23, -0.22, -0.23], quat: [0.9836, -0.0270, -0.1784, 0.0044], duration: 0.8}}
  - {t: 1.2, gains: {task: com, field: kp, values: [150, 150, 150], ramp: 0.2}}
  - {t: 1.5, operator: walk-forward}
  - {t: 2.3, push: {body: pelvis, force: [0, 30, 0], duration: 0.1}}
