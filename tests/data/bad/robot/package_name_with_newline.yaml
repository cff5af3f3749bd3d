name: wam7
urdf: ../../../../data/robots/wam/wam7.urdf
base_link: wam_base
tool_link: bhand_grasp_frame
chain_joints: [wam_j1, wam_j2, wam_j3, wam_j4, wam_j5, wam_j6, wam_j7]
packages:
  wam_description: ../../../../data/robots/wam
  "wam\ndescription": [17]
hand: ../../../../data/hands/barrett.yaml
payload: 4
