# The paper's Fig. 7: a can at the back of a shelf, behind a box too large for the hand. The
# shelf's walls, back and ceiling leave the arm one way in, through the box: the pick-and-place
# baseline cannot lift the box and finds no plan; the pushing planner sweeps the box aside (to the
# right, 0.27 m) and push-grasps the can. The can's pose is well known (sigma 3 mm), so
# pick-and-place fails because of the box, not because of U. The compartment (1.2 x 0.6 m board,
# 0.5 m clear height) leaves the elbow room for the sweep: with a 0.42 m ceiling the arm meets the
# ceiling on every sweep. Format: planner/README.md.
name: fig7_shelf
support:
  name: shelf_board
  height: 0.75
  polygon: [[-0.6, -0.3], [0.6, -0.3], [0.6, 0.3], [-0.6, 0.3]]
obstacles:
  - name: left_wall
    type: box
    dimensions: [0.04, 0.64, 0.5]
    pose:
      position: [-0.62, 0.02, 1.0]
  - name: right_wall
    type: box
    dimensions: [0.04, 0.64, 0.5]
    pose:
      position: [0.62, 0.02, 1.0]
  - name: back
    type: box
    dimensions: [1.28, 0.04, 0.5]
    pose:
      position: [0.0, 0.32, 1.0]
  - name: ceiling
    type: box
    dimensions: [1.28, 0.64, 0.03]
    pose:
      position: [0.0, 0.02, 1.265]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, 0.215, 0.75]
    sigma: [0.003, 0.003, 0.02]
    mass: 0.35
    mu: [0.1, 0.4]
  - name: big_box                   # 0.26 x 0.24 m: wider than the hand's largest aperture either way
    type: box
    dimensions: [0.26, 0.24, 0.28]
    pose:
      position: [0.07, -0.065, 0.75]
    sigma: [0.005, 0.005, 0.02]
    mass: 1.2
goal:
  object: can
options:
  mu: [0.1, 0.6]
robot:
  description: ../robots/wam.yaml
  base:
    position: [0.0, -0.75, 1.0]
    yaw: 1.5707963267948966
