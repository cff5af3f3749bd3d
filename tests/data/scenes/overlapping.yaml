# Bad input: two objects overlap at their estimates, and a third hangs off the table.
name: overlapping
support:
  name: table
  height: 0.75
  polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, 0.0]
  - name: box
    type: box
    dimensions: [0.1, 0.06, 0.2]
    pose:
      position: [0.05, 0.0]
  - name: edge_can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.48, 0.0]
goal:
  object: can
