# What the person is asked to do now (baxter_bridge -> console, /fhrc/operator_prompt).
std_msgs/Header header
string task_id
uint32 step
uint32 total_steps
uint32[] operation_indices
string text
