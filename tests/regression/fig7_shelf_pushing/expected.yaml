# The paper's Fig. 7: the pushing planner sweeps the large box aside, then push-grasps the can.
planner: pushing
status: found
moves: [big_box]
moved_by: {big_box: sweep}
