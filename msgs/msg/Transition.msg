# The motion between two consecutive plan steps (regrasp or configuration change).
#
# Trajectory contract (PlanTask plan_motions; empty trajectory otherwise):
# - joint_names: the 14 Baxter arm joints left_s0 .. left_w2, right_s0 .. right_w2 (the names of
#   Configuration.joint_names); points carry positions and velocities (rad, rad/s).
# - time_from_start starts at 0 and strictly increases. Points come every 0.1 s and at every
#   gripper event (more sparsely, at most 0.4 s apart, when the whole plan would not fit one
#   reply); the plan was timed at 100 Hz within the URDF velocity and the acceleration limits, so a
#   follower interpolates between points.
# - The first point is the `from` configuration's joints (the start configuration for from_start:
#   PlanTask.start, or Baxter's neutral pose when no start was given) and the last the `to`
#   configuration's, within 1e-3 rad. An arm that a Configuration lists no joints for (a free arm)
#   is at the neutral pose [0, -0.55, 0, 0.75, 0, 1.26, 0].
# - gripper_events lie at times of trajectory points, where the robot is at rest: the executor
#   stops following there, actuates the gripper (position 0 closed .. 100 % open), waits for it,
#   and resumes the trajectory.
uint32 from_step
uint32 to_step
bool from_start             # leaves the start configuration (PlanTask start, else the neutral pose) for steps[to_step]; from_step = to_step then
uint32 gripper_moves         # 0, 1 or 2 (thesis chapter 5)
uint32 contact_changes       # environment and robot contact changes (thesis Fig. 6.3)
trajectory_msgs/JointTrajectory trajectory   # empty when motions were not planned; see the contract above
GripperEvent[] gripper_events
