# The motion between two consecutive plan steps (regrasp or configuration change).
uint32 from_step
uint32 to_step
bool from_start             # leaves the start configuration (PlanTask start) for steps[to_step]; from_step = to_step then
uint32 gripper_moves         # 0, 1 or 2 (thesis chapter 5)
uint32 contact_changes       # environment and robot contact changes (thesis Fig. 6.3)
trajectory_msgs/JointTrajectory trajectory   # empty when motions were not planned
GripperEvent[] gripper_events
