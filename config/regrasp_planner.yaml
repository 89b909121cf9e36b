# regrasp_planner settings. Every key is optional; override one with --set key=value.
regrasp:                     # fhrc_core::regrasp::RegraspSettings: a request's 0 fields take these
  max_attempts: 3            # grasp sequences tried (Algorithm 1, PlanRegrasp)
  time_budget: 10.0          # s, the whole regrasp
  gripper_time: 0.5          # s the robot stays still while a gripper opens or closes
  min_gripper_separation: 0.15   # m between the grippers of a bimanual grasp
  intermediate_grasps: 6     # gripper placements per gripper sampled on a box's edges for the grasp graph (Fig. 5.6's g')
  intersection:
    samples: 20              # k of SampleIntersection (thesis 5.3)
    max_draws: 1000          # object poses drawn at most per SampleIntersection
    hanging_pivot: either    # what a heavy object's hanging pose turns about: kept_gripper, centre_of_mass or either (README)
workers: 0                   # requests answered at once (0: one per core); the plan service sends its transitions together
padding: 0.01                # m around the environment's boxes while searching
max_timeout: 60.0            # s, the largest budget a request may ask for
max_attempts: 20
max_intersection_samples: 200
reply_period: 0.1            # s between the reply's trajectory points (and at every gripper event); the follower interpolates
max_reply_points: 150        # keeps the reply compact; the bridge interpolates between points
