# The can (r = 3.3 cm) does not fit between the fingers at aperture 0.08 (gap 5.6 cm).
object:
  type: cylinder
  dimensions: [0.12, 0.033]
  pose: {position: [0.0, 0.2]}
pusher: {type: hand, hand: ../../../data/hands/barrett.yaml, aperture: 0.08}
motion: {start: [0, 0], direction: [0, 1], distance: 0.2}
physics: {mu: 0.5, pressure: uniform}
