# Bad input: a misspelt field must be reported, not ignored.
name: typo
support:
  name: table
  height: 0.75
  polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    colour: red
    pose:
      position: [0.0, 0.0]
goal:
  object: can
