# A mass must be positive.
name: mass_zero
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
    mass: 0
goal:
  object: can
