# PickUp's known answer: a can alone on the table (as lone_can.yaml) and a lower side table to the
# robot's right, within the arm's reach; G is only the side table's support, so the can must be
# carried there. Format: planner/README.md.
name: can_two_tables
supports:
  - name: table
    height: 0.75
    polygon: [[-0.6, -0.4], [0.3, -0.4], [0.3, 0.4], [-0.6, 0.4]]
  - name: side_table
    height: 0.65
    polygon: [[0.4, -0.5], [0.8, -0.5], [0.8, 0.0], [0.4, 0.0]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, 0.0, 0.75]
    sigma: [0.01, 0.01, 0.05]
    mass: 0.35
goal:
  object: can
robot:
  description: ../../../../data/robots/wam.yaml
  base:
    position: [0.0, -0.7, 1.0]
    yaw: 1.5707963267948966
