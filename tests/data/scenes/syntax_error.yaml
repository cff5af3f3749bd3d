# Bad input: an unclosed flow sequence.
name: broken
support:
  name: table
  height: 0.75
  polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]
objects: []
goal:
  object: can
