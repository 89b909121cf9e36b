# A composite configuration q = (q_l, q_r, p_o) with its object contacts (thesis 3.2, 6.1).
uint8 ARM_FREE=0             # the gripper does not touch the object
uint8 ARM_GRASP=1            # parallel-plate grasp
uint8 ARM_PRESS=2            # the gripper presses on the object (a frictional point contact)

string id
geometry_msgs/Pose object_pose       # p_o, object frame in base
string[] joint_names                 # Baxter joint names, e.g. left_s0 .. left_w2, right_s0 .. right_w2
float64[] joint_positions            # rad, same order as joint_names
uint8 left_mode
uint8 right_mode
geometry_msgs/Pose left_grasp        # left_gripper frame in the object frame (grasp or press)
geometry_msgs/Pose right_grasp       # right_gripper frame in the object frame
ContactRegion[] environment_contacts
