# Issue 10, item 7: a 1e-300 box reached RoundedPolygon as an internal error.
name: box_tiny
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
      yaw: 0.0
    sigma: [0.02, 0.02, 0.05]
  - name: box
    type: box
    dimensions: [1e-300, 0.06, 0.2]
    pose:
      position: [0.2, 0.1]
      yaw: 0.3
goal:
  object: can
