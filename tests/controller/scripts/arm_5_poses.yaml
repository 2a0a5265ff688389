# Five end-effector targets (world frame), 3 s apart, each reached in 2 s.
duration: 16
events:
  - {t: 1.0, teleop: {frame: ee, reference: world, pos: [0.60, 0.10, 0.45], quat: [0, 0.9239, 0.3827, 0], duration: 2.0}}
  - {t: 4.0, teleop: {frame: ee, reference: world, pos: [0.55, -0.15, 0.35], quat: [0, 1, 0, 0], duration: 2.0}}
  - {t: 7.0, teleop: {frame: ee, reference: world, pos: [0.50, 0.20, 0.55], quat: [0, 0.9659, 0, 0.2588], duration: 2.0}}
  - {t: 10.0, teleop: {frame: ee, reference: world, pos: [0.65, 0.00, 0.30], quat: [0, 0.9239, 0, 0.3827], duration: 2.0}}
  - {t: 13.0, teleop: {frame: ee, reference: world, pos: [0.45, -0.20, 0.50], quat: [0, 0.7071, 0.7071, 0], duration: 2.0}}
