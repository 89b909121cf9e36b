# Open or close a gripper at a time along a transition.
uint8 SIDE_LEFT=0
uint8 SIDE_RIGHT=1
uint8 ACTION_OPEN=0
uint8 ACTION_CLOSE=1

uint8 side
uint8 action
builtin_interfaces/Duration time_from_start
float64 position             # target opening, percent of the stroke (0 closed .. 100 open)
