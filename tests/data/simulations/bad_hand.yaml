object:
  type: cylinder
  dimensions: [0.12, 0.033]
  pose: {position: [0.0, 0.2]}
pusher:
  type: hand
  hand: hands/broken_hand.yaml
  aperture: 0.16
motion: {start: [0, 0], direction: [0, 1], distance: 0.2}
physics: {mu: 0.5, pressure: uniform}
