# Issue 10, item 10: the robot description a scene names must be a regular file.
name: robot_description_endless_stream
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
  description: /dev/zero
  base:
    position: [0.0, -0.7, 1.0]
    yaw: 1.5707963267948966
