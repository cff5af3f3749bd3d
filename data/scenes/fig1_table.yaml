# The default scene, the paper's Fig. 1: a red can to grasp at the back of a table, behind a box
# too large for the hand (0.26 x 0.24 m, wider than the largest aperture either way); a dumbbell
# too heavy to lift (6 kg, over the arm's 4 kg payload) lies to the right of the box, where the
# box must go. The pushing planner plans backwards: the push-grasp of the can needs the box moved;
# the box can only be swept to the right (the WAM reaches sweeps towards +x only), into the
# dumbbell's place; so it first sweeps the dumbbell away (up and to the right, along its length),
# then sweeps the box to the right, then push-grasps the can. The table (1.4 x 0.9 m) extends
# further right of the robot than left, to leave room for the dumbbell. The can's pose is well
# known, so the pick-and-place baseline fails because of the box (it cannot lift it), not because
# of U. Format: planner/README.md.
name: fig1_table
support:
  name: table
  height: 0.75
  polygon: [[-0.55, -0.45], [0.85, -0.45], [0.85, 0.45], [-0.55, 0.45]]
objects:
  - name: red_can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, 0.22, 0.75]
    sigma: [0.003, 0.003, 0.02]      # well known, so that a direct grasp is certain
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
      position: [0.48, -0.08, 0.75]
      yaw: 0.7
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
