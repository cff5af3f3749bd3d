# A wide round bin (too wide for every aperture: radius 0.13 m) alone on the table: it can only be
# swept. The test gives a negative goal region over its spot: it must be swept out.
name: sweep_bin
support:
  name: table
  height: 0.75
  polygon: [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
objects:
  - name: bin
    type: cylinder
    dimensions: [0.25, 0.13]
    pose:
      position: [0.0, 0.05, 0.75]
    sigma: [0.01, 0.01, 0.05]
    mass: 0.5
goal:
  object: bin
robot:
  description: ../../../../data/robots/wam.yaml
  base:
    position: [0.0, -0.7, 1.0]
    yaw: 1.5707963267948966
