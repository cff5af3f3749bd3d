# The paper's Fig. 7: the pick-and-place baseline cannot lift the large box out of the can's way.
planner: pick-and-place
status: no_plan
failure_contains: "could not move 'big_box' out of the way of the direct-grasp of 'can'"
