# The default scene (the paper's Fig. 1): the box is swept out of the can's way first.
planner: pushing
status: found
moves: [big_box]
moved_by: {big_box: sweep}
