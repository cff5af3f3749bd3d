# A friction range given high end first.
name: mu_reversed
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
    mu: [0.8, 0.2]
goal:
  object: can
