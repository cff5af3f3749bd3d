# The default scene: a cluttered table and a soda can to reach, with the paper's high pose
# uncertainty on the can (sigma 2 cm, 0.05 rad). Format: planner/README.md.
name: tabletop
support:
  name: table
  height: 0.75
  polygon: [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]      # height, radius
    pose:
      position: [0.0, 0.0, 0.75]
      yaw: 0.0
    sigma: [0.02, 0.02, 0.05]
    mass: 0.35                      # kg
    mu: [0.1, 0.4]                  # smooth aluminium: less friction than the default
  - name: juice_box
    type: box
    dimensions: [0.10, 0.06, 0.20]
    pose:
      position: [0.20, 0.08]
      yaw: 0.4
    sigma: [0.01, 0.01, 0.05]
    mass: 0.25
  - name: cereal_box                # too large for the hand to grasp
    type: box
    dimensions: [0.20, 0.15, 0.25]
    pose:
      position: [-0.26, 0.16]
      orientation: [0.0, 0.0, -0.0998334166, 0.9950041653]   # yaw -0.2
    sigma: [0.01, 0.01, 0.05]
    mass: 0.45
  - name: can_2
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.04, 0.23]
    sigma: [0.01, 0.01, 0.05]
    mass: 0.35
    mu: [0.1, 0.4]
  - name: mug
    type: cylinder
    dimensions: [0.10, 0.04]
    pose:
      position: [-0.30, -0.26]
    sigma: [0.01, 0.01, 0.05]
    mass: 0.3
  - name: dumbbell                  # heavy: pushing it is not an option
    type: box
    dimensions: [0.25, 0.08, 0.08]
    pose:
      position: [0.40, 0.28]
      yaw: -0.5
    sigma: [0.01, 0.01, 0.05]
    mass: 4.0
    movable: false                  # the planner never moves it
  - name: spice_jar
    type: box
    dimensions: [0.08, 0.08, 0.15]
    pose:
      position: [-0.42, -0.22]
      yaw: 0.8
    sigma: [0.01, 0.01, 0.05]
    mass: 0.2
goal:
  object: can
options:
  mu: [0.1, 0.6]                    # pusher-object friction of every object that gives none
  epsilon: 0.01
  uncertainty_slices: 16
  goal_slices: 36
robot:                              # the arm that works here (planner/README.md, "Robot description files")
  description: ../robots/wam.yaml   # relative to this file
  base:                             # the WAM's base frame (at its shoulder) in the world
    position: [0.0, -0.7, 1.0]      # beside the table's -y edge, 25 cm above its top
    yaw: 1.5707963267948966         # facing +y, across the table
