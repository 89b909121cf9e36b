# The object the robot holds. The object frame is at the shape's geometric centre; boards are
# thin along z, their top surface at z = +thickness/2.
uint8 SHAPE_BOX=0            # rectangular board: dimensions = [size_x, size_y, size_z]
uint8 SHAPE_CYLINDER=1       # round board: dimensions = [radius, height], axis along z
uint8 SHAPE_CONVEX=2         # any convex shape: the convex hull of vertices

string name
uint8 shape
float64[] dimensions         # m
geometry_msgs/Point[] vertices   # SHAPE_CONVEX only, object frame, m
float64 mass                 # kg
geometry_msgs/Point centre_of_mass   # object frame, m
float64 friction             # Coulomb coefficient at the object's contacts
