# The paper's Fig. 8: high pose uncertainty on every object (sigma_xy = 2 cm, sigma_theta = 0.05
# rad). The pick-and-place baseline finds no plan: no direct grasp of the can is certain (U does
# not fit inside the hand's direct-grasp region). The pushing planner plans around it: it sweeps
# can_2 (in front of the can) to the right, first sweeping the mug, which the arm of that sweep
# would hit, up and to the right, and then push-grasps the can; can_3 stays where it is.
# Format: planner/README.md.
name: fig8_uncertainty
support:
  name: table
  height: 0.75
  polygon: [[-0.7, -0.45], [0.7, -0.45], [0.7, 0.45], [-0.7, 0.45]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, 0.16, 0.75]
    sigma: [0.02, 0.02, 0.05]
    mass: 0.35
    mu: [0.1, 0.4]
  - name: can_2
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, -0.06, 0.75]
    sigma: [0.02, 0.02, 0.05]
    mass: 0.35
    mu: [0.1, 0.4]
  - name: mug
    type: cylinder
    dimensions: [0.10, 0.04]
    pose:
      position: [-0.45, 0.0, 0.75]
    sigma: [0.02, 0.02, 0.05]
    mass: 0.3
  - name: can_3
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.35, 0.25, 0.75]
    sigma: [0.02, 0.02, 0.05]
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
