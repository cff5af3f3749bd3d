name: lost
urdf: nowhere/arm.urdf
base_link: base
tool_link: tool
chain_joints: [j1]
hand: ../../../../data/hands/barrett.yaml
payload: 4
