object:
  type: box
  dimensions: [0.1, 0.06, 0.2
  pose: {position: [0, 0.2]}
