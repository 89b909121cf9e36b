# An accepted task with every operation modelled; task_intake publishes it on /fhrc/tasks
# (transient-local: a late subscriber gets it too).
std_msgs/Header header
string id
string description
ObjectDescription object
ModelledOperation[] operations
