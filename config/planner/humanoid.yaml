# Planner: humanoid DCM walking (format: planner/include/rpc/planner/planner_config.hpp)
robot: humanoid           # the robot file: DCM height (com_height) and gravity
footsteps:
  step_length: 0.10       # m per footstep (forward/backward)
  step_width: 0.16        # m between the foot centres (hips 0.18 m apart; narrower = less sway)
  strafe_length: 0.05     # m per footstep sideways
  turn_angle: 0.19635     # rad per footstep (11.25 deg: 45 deg per plan)
  num_steps: 4            # body increments per plan (+1 closing step)
  min_separation: 0.10
dcm:
  t_transfer: 0.3         # s, initial weight transfer
  t_ds: 0.15              # s, double support between steps
  t_ss: 0.4               # s, single support (swing)
  alpha_ds: 0.5
  t_settle: 0.6           # s, final settle
segment_resolution: 0.05  # s per exported Hermite piece
max_steps: 20
in_place_steps: 20
max_stance_width: 0.5
min_stance_width: 0.05
max_stance_height_diff: 0.05
max_slope: 0.35          # rad (20 deg): a continuation on a steeper estimated ground is refused
velocity:                 # walk-velocity: continuous walking, replanned at every touchdown
  horizon: 3              # body increments per plan (+1 closing step)
  max_step_length: 0.15   # m per footstep (0.27 m/s at 0.55 s per step)
  max_step_turn: 0.25     # rad per footstep
