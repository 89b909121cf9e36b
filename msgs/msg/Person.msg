# The person applying the operations (thesis chapter 7).
uint8 HAND_RIGHT=0
uint8 HAND_LEFT=1

float64 height               # m
float64 mass                 # kg
uint8 handedness
geometry_msgs/Point standing_area_min   # where the person may stand: a box in base, m
geometry_msgs/Point standing_area_max
