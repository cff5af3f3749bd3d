# The paper's Fig. 6: the pushing planner sweeps the large box and moves nothing else. (The
# paper's pick-and-place plan, which lifts two other objects to go round the box, is not found
# yet: README, "Open".)
planner: pushing
status: found
moves: [big_box]
moved_by: {big_box: sweep}
