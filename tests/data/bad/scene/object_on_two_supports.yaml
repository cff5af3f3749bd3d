# Without z the can could be on the table or on the shelf above it.
name: object_on_two_supports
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
      position: [-0.3, 0.0]
goal:
  object: can
