# A minimal sequence of stable configurations covering a task (thesis chapters 5 and 6).
std_msgs/Header header
string task_id
Configuration[] configurations
PlanStep[] steps
Transition[] transitions     # transitions[k] connects steps[k] and steps[k+1]
uint32 regrasp_count
uint32 configuration_changes
string[] layer_names         # planning layers, e.g. "stable_configurations", "operation_graph"
float64[] layer_times        # s, same order
