# Conic model of a forceful operation (thesis section 4.1.2, Fig. 4.3), in the operation's tool frame.
# The operation force lies in an elliptic cone about tool +z; the nF-edged circumscribed pyramid's
# edges are the primitive forces used by every stability check.
float64 fz            # force along the operation axis (tool +z), N
float64 fx            # deviation: semi-axis of the force ellipse along tool x at the cone's tip, N
float64 fy            # deviation: semi-axis of the force ellipse along tool y, N
float64 tz            # torque about the operation axis (drilling), N m
uint32 n_primitives   # nF, the number of pyramid edges (3..64); the thesis uses 4
