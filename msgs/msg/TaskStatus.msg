# The state of a task, on /fhrc/task_status.
uint8 STATE_ACCEPTED=1
uint8 STATE_REJECTED=2
uint8 STATE_PLANNING=3
uint8 STATE_PLANNED=4
uint8 STATE_EXECUTING=5
uint8 STATE_DONE=6
uint8 STATE_FAILED=7
uint8 STATE_ABORTED=8

uint16 ERROR_NONE=0
uint16 ERROR_NON_FINITE=1            # a NaN or infinite number
uint16 ERROR_BAD_QUATERNION=2        # an orientation that is not a unit quaternion
uint16 ERROR_OFF_SURFACE=3           # an operation pose not on the object's surface
uint16 ERROR_UNKNOWN_OPERATION_TYPE=4
uint16 ERROR_NO_OPERATIONS=5
uint16 ERROR_TOO_MANY_OPERATIONS=6
uint16 ERROR_BAD_OBJECT=7            # shape, dimensions, mass, centre of mass or friction
uint16 ERROR_BAD_MODEL=8             # an operation model out of range, or missing for a custom one
uint16 ERROR_BAD_ID=9                # an id that is too long, has bad characters or is already taken
uint16 ERROR_INTERNAL=99

std_msgs/Header header
string task_id
uint8 state
uint16 error_code
string field                 # the offending field, e.g. "operations[3].model.fz"; empty when ok
string message               # human-readable
