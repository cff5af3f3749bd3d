# The default table and a lower side table to its right, with a can on it: objects rest on
# either support, each at its support's height (position z chooses when the polygons overlap in
# x, y; here they do not). Format: planner/README.md.
name: two_tables
supports:
  - name: table
    height: 0.75
    polygon: [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
  - name: side_table
    height: 0.6
    polygon: [[0.7, -0.6], [1.1, -0.6], [1.1, -0.1], [0.7, -0.1]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.85, -0.35, 0.6]
    sigma: [0.01, 0.01, 0.05]
    mass: 0.35
  - name: mug
    type: cylinder
    dimensions: [0.10, 0.04]
    pose:
      position: [0.95, -0.2]
    mass: 0.3
  - name: juice_box
    type: box
    dimensions: [0.10, 0.06, 0.20]
    pose:
      position: [0.20, 0.08, 0.75]
      yaw: 0.4
  - name: dumbbell
    type: box
    dimensions: [0.25, 0.08, 0.08]
    pose:
      position: [0.27, -0.19]
      yaw: -0.5
    mass: 4.0
    movable: false
goal:
  object: can
options:
  mass: 0.4                         # objects that give no mass
  mu: [0.0, 0.9]
robot:
  description: ../../../data/robots/wam.yaml
  base:
    position: [0.0, -0.7, 1.0]
    yaw: 1.5707963267948966
