# The large sweep of issue 12: 625 seeds x 4 grid points x 8 cells = 20,000 scenes.
# bitangent experiment --config docs/study/sweep/config.yaml --out DIR [--executor dask]
n_static: [2, 4, 8, 16]
n_dynamic: [4, 8]
seeds: 625
base_seed: 20210001
planners: [pst, vct, visibility]
policies: [delay]
bootstrap: 2000
figures: false
scene:
  max_static: 16
  max_people: 8
  radius: [25.0, 50.0]   # smaller obstacles, so that 16 fit beside the start-goal line
  cross: [-200.0, 200.0]
grid:
  robot_radius: [5.0, 10.0]
  speed_factor: [[0.5, 1.0], [1.0, 2.0]]   # people's speed, in robot steps
