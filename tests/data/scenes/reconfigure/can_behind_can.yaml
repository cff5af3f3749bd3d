# The goal can in a pocket of fixed boxes open only towards the robot, and a second can in the
# pocket's mouth: every push-grasp of the goal goes through the second can, so it is moved out
# of the way first (two planning steps, executed deepest first).
name: can_behind_can
support:
  name: table
  height: 0.75
  polygon: [[-0.7, -0.45], [0.7, -0.45], [0.7, 0.45], [-0.7, 0.45]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, 0.12, 0.75]
    sigma: [0.01, 0.01, 0.05]
    mass: 0.35
  - name: blocker
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, -0.04, 0.75]
    sigma: [0.01, 0.01, 0.05]
    mass: 0.35
  - name: left_wall
    type: box
    dimensions: [0.06, 0.40, 0.20]
    pose:
      position: [-0.27, 0.12, 0.75]
    sigma: [0.002, 0.002, 0.005]
    movable: false
  - name: right_wall
    type: box
    dimensions: [0.06, 0.40, 0.20]
    pose:
      position: [0.27, 0.12, 0.75]
    sigma: [0.002, 0.002, 0.005]
    movable: false
  - name: back_wall
    type: box
    dimensions: [0.46, 0.06, 0.20]
    pose:
      position: [0.0, 0.36, 0.75]
    sigma: [0.002, 0.002, 0.005]
    movable: false
goal:
  object: can
robot:
  description: ../../../../data/robots/wam.yaml
  base:
    position: [0.0, -0.75, 1.0]
    yaw: 1.5707963267948966
