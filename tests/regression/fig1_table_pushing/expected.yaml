# The default scene (the paper's Fig. 1): the pushing planner moves the box and the dumbbell
# first, both by sweeps (the dumbbell out of the box sweep's way), then push-grasps the can.
planner: pushing
status: found
moves: [big_box, dumbbell]
moved_by: {big_box: sweep, dumbbell: sweep}
