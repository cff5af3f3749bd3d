# No pressure distribution on a can of radius 0.033 m has a limit-surface constant of 0.05 m.
name: c_beyond_radius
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
    c: [0.01, 0.05]
goal:
  object: can
