# At most 8 supports (geometry/physical_limits.hpp).
name: too_many_supports
supports:
  - name: s0
    height: 0.75
    polygon: [[0, 0], [0.5, 0], [0.5, 0.5], [0, 0.5]]
  - name: s1
    height: 0.75
    polygon: [[1, 0], [1.5, 0], [1.5, 0.5], [1, 0.5]]
  - name: s2
    height: 0.75
    polygon: [[2, 0], [2.5, 0], [2.5, 0.5], [2, 0.5]]
  - name: s3
    height: 0.75
    polygon: [[3, 0], [3.5, 0], [3.5, 0.5], [3, 0.5]]
  - name: s4
    height: 0.75
    polygon: [[4, 0], [4.5, 0], [4.5, 0.5], [4, 0.5]]
  - name: s5
    height: 0.75
    polygon: [[5, 0], [5.5, 0], [5.5, 0.5], [5, 0.5]]
  - name: s6
    height: 0.75
    polygon: [[6, 0], [6.5, 0], [6.5, 0.5], [6, 0.5]]
  - name: s7
    height: 0.75
    polygon: [[7, 0], [7.5, 0], [7.5, 0.5], [7, 0.5]]
  - name: s8
    height: 0.75
    polygon: [[8, 0], [8.5, 0], [8.5, 0.5], [8, 0.5]]
objects:
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.25, 0.25]
goal:
  object: can
