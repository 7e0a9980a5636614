# A small study: 20 seeds per cell, the default grid; run with
#   bitangent experiment --config examples/study_small.yaml --out study_small
seeds: 20
base_seed: 20210001
n_static: [2, 4]
n_dynamic: [2, 4, 6]
planners: [pst, vct, visibility]
policies: [delay, wait, paper]
bootstrap: 2000
scene:
  robot_radius: 10.0
  step: 4.0
