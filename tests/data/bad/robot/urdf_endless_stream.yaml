# Issue 10, item 10: a URDF path to an endless stream was read without limit (4 GB in 25 s).
name: lost
urdf: /dev/zero
base_link: wam_base
tool_link: bhand_grasp_frame
chain_joints: [wam_j1, wam_j2, wam_j3, wam_j4, wam_j5, wam_j6, wam_j7]
packages:
  wam_description: ../../../../data/robots/wam
hand: ../../../../data/hands/barrett.yaml
payload: 4
