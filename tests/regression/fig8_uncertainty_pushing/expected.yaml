# The paper's Fig. 8: under high uncertainty the pushing planner still plans, sweeping what is in
# the way of the can's push-grasp.
planner: pushing
status: found
moved_by: {can_2: sweep}
max_moves: 2
