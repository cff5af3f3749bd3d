# An obstacle mesh with a hole bounds no solid.
name: obstacle_mesh_open
support:
  name: table
  height: 0.75
  polygon: [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.0, 0.0]
goal:
  object: can
obstacles:
  - name: bin
    type: mesh
    mesh: meshes/open_box.obj
    pose:
      position: [0.0, 0.6, 1.0]
