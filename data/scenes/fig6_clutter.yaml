# The paper's Fig. 6 (best attempt; see the note): a can behind a box too large for the hand
# (0.26 x 0.24 m), with other cans and a mug around. The pushing planner sweeps the box aside
# (0.27 m to the right) and push-grasps the can: one object moved. The paper's pick-and-place
# baseline picks up two other objects to get around the box; here it finds no plan: its goal
# grasp search returns one candidate, in the same direction order as the push-grasp search, and
# that candidate's arm crosses the box, which PickUp cannot lift (no aperture fits). Every pose
# has a small uncertainty (sigma 3 mm) so that direct grasps are certain. Format:
# planner/README.md.
# Note: the planner (one candidate per action search, no backtracking over the goal grasp, both
# searches ordering directions alike) gives no layout found so far where pick-and-place goes
# around the box while the pushing planner goes through it; with the box made `movable: false`,
# no direct grasp of a can behind it avoids it either (the arm must cross it).
name: fig6_clutter
support:
  name: table
  height: 0.75
  polygon: [[-0.7, -0.45], [0.7, -0.45], [0.7, 0.45], [-0.7, 0.45]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, 0.22, 0.75]
    sigma: [0.003, 0.003, 0.02]
    mass: 0.35
    mu: [0.1, 0.4]
  - name: big_box                   # 0.26 x 0.24 m: wider than the hand's largest aperture either way
    type: box
    dimensions: [0.26, 0.24, 0.28]
    pose:
      position: [0.08, -0.06, 0.75]
    sigma: [0.005, 0.005, 0.02]
    mass: 1.2
  - name: can_2
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [-0.36, 0.20, 0.75]
    sigma: [0.003, 0.003, 0.02]
    mass: 0.35
    mu: [0.1, 0.4]
  - name: mug
    type: cylinder
    dimensions: [0.10, 0.04]
    pose:
      position: [-0.45, 0.32, 0.75]
    sigma: [0.003, 0.003, 0.02]
    mass: 0.3
  - name: can_3
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.32, 0.22, 0.75]
    sigma: [0.003, 0.003, 0.02]
    mass: 0.35
    mu: [0.1, 0.4]
goal:
  object: can
options:
  mu: [0.1, 0.6]
robot:
  description: ../robots/wam.yaml
  base:
    position: [0.0, -0.75, 1.0]
    yaw: 1.5707963267948966
