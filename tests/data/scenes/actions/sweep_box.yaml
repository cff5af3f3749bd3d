# The cereal box of data/scenes/tabletop.yaml (too wide to grasp) alone in the middle of the
# table, with that scene's friction range, so the shipped sweep traces (data/captures) serve it.
# The test gives a negative goal region over the box's spot: it must be swept out.
name: sweep_box
support:
  name: table
  height: 0.75
  polygon: [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
objects:
  - name: cereal_box
    type: box
    dimensions: [0.20, 0.15, 0.25]
    pose:
      position: [0.0, 0.05, 0.75]
    sigma: [0.01, 0.01, 0.05]
    mass: 0.45
goal:
  object: cereal_box
options:
  mu: [0.1, 0.6]
robot:
  description: ../../../../data/robots/wam.yaml
  base:
    position: [0.0, -0.7, 1.0]
    yaw: 1.5707963267948966
