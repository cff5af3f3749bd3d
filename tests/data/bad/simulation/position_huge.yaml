# Issue 10, item 7: a position of 1e308 reached the geometry as an internal error.
object:
  type: cylinder
  dimensions: [0.12, 0.033]
  pose: {position: [0.06, 1e308], yaw: 0}
pusher:
  type: hand
  hand: ../../../../data/hands/barrett.yaml
  aperture: 0.16
motion:
  start: [0, 0]
  direction: [0, 1]
  distance: 0.2
physics:
  mu: 0.5
  pressure: uniform
