# The person's button press (/fhrc/operator; thesis 4.3: the Regrasp button).
uint8 NEXT=0                 # the operations in hand are done: go on
uint8 REGRASP=1              # the same as NEXT, as the thesis' interface names it
uint8 ABORT=2                # stop the execution

std_msgs/Header header
string task_id
uint8 command
