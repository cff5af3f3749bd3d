# A can 0.12 m tall on the table reaches into the slab of a shelf board 0.1 m above it.
name: object_under_shelf
supports:
  - name: table
    height: 0.75
    polygon: [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
  - name: shelf
    height: 0.85
    polygon: [[-0.6, -0.4], [0.0, -0.4], [0.0, 0.4], [-0.6, 0.4]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [-0.3, 0.0, 0.75]
goal:
  object: can
