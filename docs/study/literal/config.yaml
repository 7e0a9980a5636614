n_static:
- 2
- 4
n_dynamic:
- 2
- 4
- 6
seeds: 50
base_seed: 20210001
planners:
- pst
- vct
- visibility
policies:
- delay
- paper_straight
ablations: []
bootstrap: 10000
d_max: 2000
people_margin: 0.0
figures: false
scene: {}
planner_options: {}
paper_literal: true
design: nested
grid: {}
scene_resolved:
  width: 800.0
  height: 600.0
  start:
  - 60.0
  - 60.0
  goal:
  - 740.0
  - 540.0
  robot_radius: 10.0
  step: 4.0
  dt: 0.1
  static_margin: 1.0
  vertices:
  - 3
  - 8
  radius:
  - 40.0
  - 80.0
  radius_jitter:
  - 0.6
  - 1.0
  along:
  - 0.2
  - 0.8
  cross:
  - -110.0
  - 110.0
  placement: corridor
  gap_extra: 4.0
  sg_clearance: 20.0
  person_radius: 10.0
  speed_factor:
  - 0.5
  - 1.5
  cross_frac:
  - 0.1
  - 0.9
  cross_time_factor:
  - 0.2
  - 1.2
  people_through_static: false
  d_max: 2000
  max_static: 4
  max_people: 6
  obs_noise_px: 0.0
  bounce: false
  random_sg: false
  turn_rate: null
