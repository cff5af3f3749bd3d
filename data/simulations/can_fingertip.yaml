# A 3.3 cm can pushed by the hand at aperture 0.16 m: it first touches the right fingertip on its
# inner side, rolls in between the fingers and is captured against the palm.
# Format: planner/README.md ("Push simulation files"); world frame, metres, radians.
object:
  type: cylinder
  dimensions: [0.12, 0.033]    # [height, radius], as in scene files
  pose: {position: [0.06, 0.13], yaw: 0}
pusher:
  type: hand
  hand: ../hands/barrett.yaml  # relative to this file
  aperture: 0.16
motion:
  start: [0, 0]
  direction: [0, 1]            # or a yaw in radians
  distance: 0.2
physics:
  mu: 0.5
  pressure: uniform            # uniform | rim | point, or c: <metres>
