# A shelf in front of the WAM: one board 0.8 x 0.4 m at z = 0.9 (the support), two side walls,
# a back and a ceiling (box obstacles, touching the board's edges), and five objects on the board
# with their masses and friction. Format: planner/README.md.
name: shelf
supports:
  - name: board
    height: 0.9
    polygon: [[-0.4, -0.2], [0.4, -0.2], [0.4, 0.2], [-0.4, 0.2]]
obstacles:                          # never moved; the box's position is its centre
  - name: left_wall
    type: box
    dimensions: [0.04, 0.44, 0.47]  # x [-0.44, -0.40], y [-0.2, 0.24], z [0.87, 1.34]
    pose:
      position: [-0.42, 0.02, 1.105]
  - name: right_wall
    type: box
    dimensions: [0.04, 0.44, 0.47]
    pose:
      position: [0.42, 0.02, 1.105]
  - name: back
    type: box
    dimensions: [0.80, 0.04, 0.47]  # x [-0.4, 0.4], y [0.2, 0.24]
    pose:
      position: [0.0, 0.22, 1.105]
      yaw: 0.0
  - name: ceiling
    type: box
    dimensions: [0.80, 0.40, 0.04]  # z [1.30, 1.34]
    pose:
      position: [0.0, 0.0, 1.32]
      orientation: [0.0, 0.0, 0.0, 1.0]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, -0.08, 0.9]
    sigma: [0.02, 0.02, 0.05]
    mass: 0.35
    mu: [0.2, 0.6]
  - name: juice_box
    type: box
    dimensions: [0.10, 0.06, 0.20]
    pose:
      position: [0.18, 0.06]
      yaw: 0.4
    mass: 0.3
  - name: cereal_box
    type: box
    dimensions: [0.20, 0.08, 0.30]
    pose:
      position: [-0.22, 0.12]
    mass: 0.5
    c: [0.03, 0.1]
  - name: jar
    type: cylinder
    dimensions: [0.15, 0.04]
    pose:
      position: [0.28, -0.1]
    mass: 0.6
  - name: paint_tin                 # heavy and wedged in: never moved
    type: cylinder
    dimensions: [0.10, 0.06]
    pose:
      position: [-0.3, -0.11]
    mass: 4.0
    movable: false
goal:
  object: can
options:
  mu: [0.1, 0.8]                    # every object's friction range unless it gives its own
robot:
  description: ../../../data/robots/wam.yaml
  base:
    position: [0.0, -0.7, 1.0]
    yaw: 1.5707963267948966
