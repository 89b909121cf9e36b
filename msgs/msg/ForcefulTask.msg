# A forceful task: a sequence of forceful operations on one object (thesis Eq. 3.2).
# Publish it on /fhrc/task; task_intake answers on /fhrc/task_status.
std_msgs/Header header
string id                    # empty: task_intake assigns one ("task-<n>")
string description
ObjectDescription object
ForcefulOperation[] operations   # in the order the person applies them
