# Issue 10, item 7: push distances are at most 1 m.
object:
  type: cylinder
  dimensions: [0.12, 0.033]
  pose: {position: [0.06, 0.13], yaw: 0}
pusher:
  type: hand
  hand: ../../../../data/hands/barrett.yaml
  aperture: 0.16
motion:
  start: [0, 0]
  direction: [0, 1]
  distance: 1e308
physics:
  mu: 0.5
  pressure: uniform
