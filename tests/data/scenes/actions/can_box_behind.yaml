# A can with a box right behind it as seen from the robot (in avoidVol): pushes that go through
# the box are refused, a side direction is found.
name: can_box_behind
support:
  name: table
  height: 0.75
  polygon: [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, 0.0, 0.75]
    sigma: [0.01, 0.01, 0.05]
    mass: 0.35
  - name: box
    type: box
    dimensions: [0.30, 0.10, 0.20]
    pose:
      position: [0.0, 0.17]
    sigma: [0.005, 0.005, 0.02]
    mass: 0.5
goal:
  object: can
robot:
  description: ../../../../data/robots/wam.yaml
  base:
    position: [0.0, -0.7, 1.0]
    yaw: 1.5707963267948966
