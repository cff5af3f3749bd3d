# Obstacles are boxes or meshes.
name: obstacle_unknown_type
support:
  name: table
  height: 0.75
  polygon: [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, 0.0]
goal:
  object: can
obstacles:
  - name: ball
    type: sphere
    pose:
      position: [0.0, 0.6, 1.0]
