# Terrain (issue 17): walk-velocity 0.2 m/s forward over the terrain scene (5 deg ramp up, plateau,
# ramp down, 2 cm step up and down: tests/walking/config/humanoid_*_terrain.yaml), then walk-stop.
duration: 23.0
min_base_height: 0.55
max_other_contacts: 0
events:
  - {t: 2.0, operator: walk-velocity, values: [0.2, 0.0, 0.0]}
  - {t: 19.5, operator: walk-stop}
