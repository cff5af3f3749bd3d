# The default scene: the baseline can lift neither the box (too large) nor the dumbbell (too heavy).
planner: pick-and-place
status: no_plan
