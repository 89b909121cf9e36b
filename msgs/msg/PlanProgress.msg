# Progress of a running /fhrc/plan request, on /fhrc/plan_progress.
std_msgs/Header header
string task_id
string layer
float32 fraction             # 0..1 over the whole plan
string message
