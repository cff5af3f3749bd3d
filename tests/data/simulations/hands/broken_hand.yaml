name: broken
palm_width: 0.28
finger_radius: -0.012
finger_length: 0.09
wrist_length: 0.12
pushing_height: 0.03
aperture: [0.16]
