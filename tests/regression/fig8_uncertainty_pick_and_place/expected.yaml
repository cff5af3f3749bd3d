# The paper's Fig. 8: no direct grasp of the can is certain when sigma is 2 cm.
planner: pick-and-place
status: no_plan
failure_contains: "U is not inside the direct-grasp region"
