# A Barrett-like three-finger hand at the pushing height, as the pushing mechanics see it: the palm
# is a straight segment, the two pushing fingers are capsules. Lengths in metres.
# Format: planner/README.md ("Hand description files").
name: barrett_like
palm_width: 0.28        # the palm segment, centred on the hand axis
finger_radius: 0.012    # fingers are 2.4 cm thick capsules
finger_length: 0.09     # palm line to fingertip
wrist_length: 0.12      # palm line back to the end of the wrist link (the sweep's far end)
pushing_height: 0.06    # height of the profile above the support: the WAM's palm (4.5 cm radius) and wrist (5.1 cm) clear the table
# The 9 push-grasp apertures (distance between the finger axes), as in the paper.
apertures: [0.08, 0.10, 0.12, 0.14, 0.16, 0.18, 0.20, 0.22, 0.24]
