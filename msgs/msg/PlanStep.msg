# One configuration of a plan and the operations the person applies there.
uint32 configuration_index   # into ManipulationPlan.configurations
uint32[] operation_indices   # into the task's operations, in order
string instruction           # what the person is told, e.g. "Drill holes 1-4, then press Regrasp"
