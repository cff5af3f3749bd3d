# The default scene, after the paper's Fig. 1: a red can to grasp behind a box too large for the
# hand (0.26 x 0.24 m), with a dumbbell too heavy to lift (6 kg; the arm lifts 4) on the table.
# The pushing planner sweeps the box 0.26 m to the right, out of the way of the can's
# push-grasp, then push-grasps the can. (The paper's plan also moves the dumbbell; with the
# dumbbell in the box's way no plan is found yet: README, "Open".) Format: planner/README.md.
name: fig1_table
support:
  name: table
  height: 0.75
  polygon: [[-0.7, -0.45], [0.7, -0.45], [0.7, 0.45], [-0.7, 0.45]]
objects:
  - name: red_can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, 0.22, 0.75]
    sigma: [0.01, 0.01, 0.05]
    mass: 0.35
    mu: [0.1, 0.4]
  - name: big_box                   # 0.26 x 0.24 m: wider than the hand's largest aperture either way
    type: box
    dimensions: [0.26, 0.24, 0.28]
    pose:
      position: [0.05, -0.08, 0.75]
    sigma: [0.005, 0.005, 0.02]
    mass: 1.2
  - name: dumbbell                  # lying on its side; 6 kg, over the arm's 4 kg payload
    type: box
    dimensions: [0.25, 0.08, 0.08]
    pose:
      position: [0.45, 0.33, 0.75]
      yaw: 0.0                      # lying on its side at the back right
    sigma: [0.005, 0.005, 0.02]
    mass: 6.0
goal:
  object: red_can
options:
  mu: [0.1, 0.6]
robot:
  description: ../robots/wam.yaml
  base:
    position: [0.0, -0.75, 1.0]
    yaw: 1.5707963267948966
