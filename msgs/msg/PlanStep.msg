# One configuration of a plan and the operations the person applies there.
uint32 configuration_index   # into ManipulationPlan.configurations
uint32[] operation_indices   # into the task's operations, in order
string instruction           # what the person is told, e.g. "Drill holes 1-4, then press Regrasp"
bool comfort_optimised       # the configuration's pose was chosen for the person's comfort (chapter 7)
float64 muscular_comfort     # at the step's first operation (Eq. 7.9); 0 unless comfort_optimised
float64 peripersonal_comfort # Eq. 7.13, m
geometry_msgs/Pose human_body_pose   # where the person stands (body frame on the floor, base)
float64[] human_joint_positions      # the person's arm, shoulder_plane .. wrist_deviation, rad
