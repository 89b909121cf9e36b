# operation_graph_planner settings. Every key is optional; override one with --set key=value.
default_environment: flat_table   # chapter-6 requests that name none (config/environments/<name>.yaml)
max_samples: 5000                 # most candidate configurations one request may ask for
random_max_samples: 10000         # random planner: most draws per operation
max_searches: 50                  # Algorithms 1 and 2: graph searches after failed transitions
timeout: 120.0                    # s, default time limit of a request
discovery_timeout: 5.0            # s, wait for a service the planner calls
motion_batch: 0                   # plan_motions: most transitions of the best sequence planned at once (0: one per core, as regrasp_planner's workers)
grasp_candidates:                 # chapter 5: grasps on the board's edges, board held in the air
  count: 1000                     # default sample_count
  attempts_per_candidate: 40
  sampling:
    object_position: [0.55, 0.0, 0.15]   # the board's task pose in base, m
    object_yaw: 1.5707963267948966       # rad about base z: its short edges on Baxter's left and right
    mode: bimanual                       # left | right | bimanual | any
fallback_grasp_pose:              # chapter 5: the board's task pose when the one above leaves an operation uncovered
  object_position: [0.7, 0.0, 0.0]       # m in base
  object_yaws: [0.7853981633974483, -0.7853981633974483, 2.356194490192345, -2.356194490192345]  # held by two adjacent edges; []: no fallback
contact_candidates:               # chapter 6: placements on the environment with presses and grasps
  count: 1172                     # default sample_count (the thesis' largest set)
max_reply_bytes: 1000000          # bytes; the in-air circular cut with motions is 160-180 KB (60000 for peers on an unpatched rustdds)
