# Issue 10, item 10: the hand file named inside a simulation file is read only if it is a regular file.
object:
  type: cylinder
  dimensions: [0.12, 0.033]
  pose: {position: [0.06, 0.13], yaw: 0}
pusher:
  type: hand
  hand: /dev/zero
  aperture: 0.16
motion:
  start: [0, 0]
  direction: [0, 1]
  distance: 0.2
physics:
  mu: 0.5
  pressure: uniform
