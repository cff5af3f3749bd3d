name: barrett_like
palm_width: 0.28        # the palm segment, centred on the hand axis
finger_radius: 0.012    # fingers are 2.4 cm thick capsules
finger_length: 0.09     # palm line to fingertip
wrist_length: 0.12      # palm line back to the end of the wrist link (the sweep's far end)
pushing_height: 0.03    # height of the profile above the support
apertures: [0.08, 0.10, 0.12, 0.14, 0.16, 0.18, 0.20, 0.22, 0.24]
"wrist\nlength": 0.1
"wrist\nlength": 0.2
