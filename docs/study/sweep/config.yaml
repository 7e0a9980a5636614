# The large sweep of issue 12: 625 seeds x 4 grid points x 8 cells = 20,000 scenes,
# as the run wrote it. bitangent experiment --config docs/study/sweep/config.yaml --out DIR
n_static:
- 2
- 4
- 8
- 16
n_dynamic:
- 4
- 8
seeds: 625
base_seed: 20210001
planners:
- pst
- vct
- visibility
policies:
- delay
ablations: []
bootstrap: 2000
d_max: 2000
people_margin: 0.0
figures: false
scene:
  max_static: 16
  max_people: 8
  radius:
  - 25.0
  - 50.0
  cross:
  - -200.0
  - 200.0
planner_options: {}
paper_literal: false
design: nested
grid:
  robot_radius:
  - 5.0
  - 10.0
  speed_factor:
  - - 0.5
    - 1.0
  - - 1.0
    - 2.0
scene_resolved:
  width: 800.0
  height: 600.0
  start:
  - 60.0
  - 60.0
  goal:
  - 740.0
  - 540.0
  robot_radius: 5.0
  step: 4.0
  dt: 0.1
  static_margin: 1.0
  vertices:
  - 3
  - 8
  radius:
  - 25.0
  - 50.0
  radius_jitter:
  - 0.6
  - 1.0
  along:
  - 0.2
  - 0.8
  cross:
  - -200.0
  - 200.0
  placement: corridor
  gap_extra: 4.0
  sg_clearance: 20.0
  person_radius: 10.0
  speed_factor:
  - 0.5
  - 1.0
  cross_frac:
  - 0.1
  - 0.9
  cross_time_factor:
  - 0.2
  - 1.2
  people_through_static: false
  d_max: 2000
  max_static: 16
  max_people: 8
  obs_noise_px: 0.0
  bounce: false
  random_sg: false
  turn_rate: null
