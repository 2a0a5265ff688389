# VI-MPC against fixed inertia (docs/mpc.md): the humanoid walks at 0.3 m/s and turns at
# 0.5 rad/s while both arms swing out sideways and back (posture-arms_out / posture-arms_down,
# shoulder roll 0.15 -> 1.5 rad in 0.6 s each way, period 1.2 s) from 5 to 11 s; measured over
# [5.5, 11] s; then mpc-stop.
duration: 14.0
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 2.0, operator: mpc-start}
  - {t: 3.0, operator: mpc-velocity, values: [0.3, 0, 0.5]}
  - {t: 5.0, operator: posture-arms_out}
  - {t: 5.6, operator: posture-arms_down}
  - {t: 6.2, operator: posture-arms_out}
  - {t: 6.8, operator: posture-arms_down}
  - {t: 7.4, operator: posture-arms_out}
  - {t: 8.0, operator: posture-arms_down}
  - {t: 8.6, operator: posture-arms_out}
  - {t: 9.2, operator: posture-arms_down}
  - {t: 9.8, operator: posture-arms_out}
  - {t: 10.4, operator: posture-arms_down}
  - {t: 11.5, operator: mpc-stop}
