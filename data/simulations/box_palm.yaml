# A 10 x 6 x 20 cm box pushed by the hand at aperture 0.16 m along a direction 30 degrees off the
# world x axis. The box meets the palm at an angle (0.35 rad in the pusher frame), one corner
# first, turns flush with the palm and is captured.
# Format: planner/README.md ("Push simulation files"); world frame, metres, radians.
object:
  type: box
  dimensions: [0.10, 0.06, 0.20]   # [x, y, z] full sizes, as in scene files
  pose:
    position: [0.24, 0.03]
    yaw: -0.7
pusher:
  type: hand
  hand: ../hands/barrett.yaml      # relative to this file
  aperture: 0.16
motion:
  start: [0.1, -0.05]
  direction: 0.5235987756          # yaw of the push direction (pi/6); or a vector [dx, dy]
  distance: 0.2
physics:
  mu: 0.5
  pressure: uniform
options:
  step: 1.0e-4
  contact_tolerance: 2.0e-5
