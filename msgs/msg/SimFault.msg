# A fault injected into sim_baxter for tests (/fhrc/sim/fault). Faults add up; FAULT_CLEAR ends them.
uint8 FAULT_CLEAR=0              # back to a healthy robot
uint8 FAULT_DROP_FEEDBACK=1      # stop publishing /robot/joint_states and endpoint states
uint8 FAULT_FREEZE_JOINT=2       # `joint` no longer moves
uint8 FAULT_TRACKING_OFFSET=3    # `joint` is reported `value` rad away from where it is

uint8 fault
string joint
float64 value
