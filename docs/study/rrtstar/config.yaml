# OMPL RRT* beside PST, VCT and the exact planner on the default study's static scenes
# python -m bitangent.study.rrtstar docs/study/rrtstar/config.yaml OUT_DIR [JOBS]
seeds: 100
base_seed: 20210001
n_static: [2, 4]
iterations: 5000
goal_bias: 0.05
bootstrap: 2000
