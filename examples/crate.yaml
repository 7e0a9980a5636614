# The same scene as crate.json, in YAML (comments are welcome here).
name: one crate (yaml)
workspace: {min: [0, 0], max: [100, 100]}
robot: {start: [5, 5], goal: [95, 90], radius: 0.5, speed: 1.0, dt: 0.1}
obstacles:
  - id: crate
    polygon: [[20, 20], [30, 20], [30, 35], [20, 30]]
  - id: wall
    polygon: [[40, 45], [80, 45], [80, 50], [40, 50]]
  - id: U          # non-convex: PST plans on its hull, visibility on the shape itself
    polygon: [[55, 60], [75, 60], [75, 80], [70, 80], [70, 65], [60, 65], [60, 80], [55, 80]]
moving: []
