# A box obstacle standing where the can is.
name: obstacle_overlaps_object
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
  - name: crate
    type: box
    dimensions: [0.2, 0.2, 0.2]
    pose:
      position: [0.05, 0.0, 0.85]
