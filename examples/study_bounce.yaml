# Among people who do not walk straight: they bounce off the border. The offline policies
# plan on a straight prediction and are judged against the true walk; replan sees only the
# past. Results: docs/crowds.md, "The paper's study, replanned"; measured in
# docs/crowds_log.md, "In `bitangent experiment`". Run with:
#   bitangent experiment --config examples/study_bounce.yaml --out study_bounce --quiet
seeds: 100
base_seed: 20210001
n_static: [4]
n_dynamic: [6]
planners: [visibility]
policies: [delay, replan]
bootstrap: 2000
figures: false
scene:
  bounce: true
