# A can alone on the table with the paper's high uncertainty (sigma 2 cm, 0.05 rad): a push-grasp
# funnels it into the hand; a direct grasp cannot (U is wider than the direct-grasp region).
name: lone_can
support:
  name: table
  height: 0.75
  polygon: [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, 0.0, 0.75]
    sigma: [0.02, 0.02, 0.05]
    mass: 0.35
goal:
  object: can
robot:
  description: ../../../../data/robots/wam.yaml
  base:
    position: [0.0, -0.7, 1.0]
    yaw: 1.5707963267948966
