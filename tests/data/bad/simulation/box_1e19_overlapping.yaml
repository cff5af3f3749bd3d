# Issue 10, item 7: a box 1e19 m long overlapping the hand passed the start-penetration check (its
# vertices sat where doubles are 1024 m apart).
object:
  type: box
  dimensions: [1e19, 0.06, 0.2]
  pose: {position: [0.0, 0.02], yaw: 0}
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
