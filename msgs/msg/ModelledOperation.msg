# A forceful operation with its conic model expanded into primitive wrenches (thesis 4.1.2).
# Wrenches are [force; torque] of the operation ON the object.
uint32 index                 # position in the task
ForcefulOperation operation  # model filled in (use_default_model is false)
geometry_msgs/Wrench[] primitives_tool     # nF edges of the pyramid, tool frame, at the tool origin
geometry_msgs/Wrench[] primitives_object   # the same wrenches about the object-frame origin, object frame
