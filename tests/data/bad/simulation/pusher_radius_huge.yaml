# Issue 10, item 7: a pusher radius of 1e308 was accepted.
object:
  type: cylinder
  dimensions: [0.12, 0.033]
  pose: {position: [0.06, 0.13], yaw: 0}
pusher:
  type: circle
  radius: 1e308
motion:
  start: [0, 0]
  direction: [0, 1]
  distance: 0.2
physics:
  mu: 0.5
  pressure: uniform
