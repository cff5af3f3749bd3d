# Both a single support and a list: which one is meant?
name: support_and_supports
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
supports:
  - name: side_table
    height: 0.6
    polygon: [[0.7, -0.6], [1.1, -0.6], [1.1, -0.1], [0.7, -0.1]]
