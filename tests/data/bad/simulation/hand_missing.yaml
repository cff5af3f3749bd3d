# A hand file that cannot be read is told at the field naming it.
object:
  type: cylinder
  dimensions: [0.12, 0.033]
  pose: {position: [0.06, 0.13], yaw: 0}
pusher:
  type: hand
  hand: ../../../../data/hands/no_such_hand.yaml
  aperture: 0.16
motion:
  start: [0, 0]
  direction: [0, 1]
  distance: 0.2
physics:
  mu: 0.5
  pressure: uniform
