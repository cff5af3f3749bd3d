# Issue 10, item 8: the region report's cost grows with the objects; at most 16.
name: crowded
support:
  name: table
  height: 0.75
  polygon: [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
objects:
  - name: can0
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [-0.40, 0.0]
  - name: can1
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [-0.35, 0.0]
  - name: can2
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [-0.30, 0.0]
  - name: can3
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [-0.25, 0.0]
  - name: can4
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [-0.20, 0.0]
  - name: can5
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [-0.15, 0.0]
  - name: can6
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [-0.10, 0.0]
  - name: can7
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [-0.05, 0.0]
  - name: can8
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [0.00, 0.0]
  - name: can9
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [0.05, 0.0]
  - name: can10
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [0.10, 0.0]
  - name: can11
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [0.15, 0.0]
  - name: can12
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [0.20, 0.0]
  - name: can13
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [0.25, 0.0]
  - name: can14
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [0.30, 0.0]
  - name: can15
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [0.35, 0.0]
  - name: can16
    type: cylinder
    dimensions: [0.12, 0.01]
    pose:
      position: [0.40, 0.0]
goal:
  object: can0
