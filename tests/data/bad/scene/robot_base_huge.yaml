# Issue 10, item 7: a robot base at 1e308 was accepted.
name: robot_base_huge
support:
  name: table
  height: 0.75
  polygon: [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, 0.0]
      yaw: 0.0
    sigma: [0.02, 0.02, 0.05]
  - name: box
    type: box
    dimensions: [0.1, 0.06, 0.2]
    pose:
      position: [0.2, 0.1]
      yaw: 0.3
goal:
  object: can
robot:
  description: ../../../../data/robots/wam.yaml
  base:
    position: [0.0, 1e308, 1.0]
    yaw: 1.5707963267948966
