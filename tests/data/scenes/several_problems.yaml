# Bad input: four independent problems, all of which must be reported.
name: several
support:
  name: table
  height: [0.75]
  polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
objects:
  - name: can
    type: sphere
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, 0.0]
  - name: box
    type: box
    dimensions: [0.1, 0.06]
    pose:
      position: [0.2, 0.1]
goal:
  object: mug
