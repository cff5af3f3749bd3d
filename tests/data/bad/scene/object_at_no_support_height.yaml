# z = 0.9 is neither support's height.
name: object_at_no_support_height
supports:
  - name: table
    height: 0.75
    polygon: [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
  - name: shelf
    height: 1.0
    polygon: [[-0.6, -0.4], [0.0, -0.4], [0.0, 0.4], [-0.6, 0.4]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.3, 0.0, 0.9]
goal:
  object: can
