# 4 x walk-forward (4 x 0.4 m) with the right hand held at a torso-frame pose.
duration: 22.5
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 1.0, teleop: {frame: r_hand_contact, reference: torso, pos: [0.23, -0.22, -0.23], quat: [0.9836, -0.0270, -0.1784, 0.0044], duration: 0.8}}
  - {t: 2.0, operator: walk-forward}
  - {t: 7.0, operator: walk-forward}
  - {t: 12.0, operator: walk-forward}
  - {t: 17.0, operator: walk-forward}
