# Supports and obstacles share one set of names (the collision world's static bodies).
name: obstacle_named_like_support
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
  - name: table
    type: box
    dimensions: [0.1, 0.1, 0.1]
    pose:
      position: [0.0, 0.6, 1.0]
