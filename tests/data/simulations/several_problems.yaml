# Four problems, each reported with its location.
object:
  type: cylinder
  dimensions: [0.12, -0.033]
  pose: {position: [0.06, 0.13]}
pusher:
  type: paddle
motion:
  start: [0, 0]
  direction: [0, 1]
  distanse: 0.2
physics:
  mu: 0.5
  pressure: soft
