# A contact between the object and the environment or a robot press (thesis 3.2, 6.1),
# discretised to points. Positions and normals are in the object frame; the normal points
# out of the object (the contact force pushes along -normal).
string surface               # the environment surface or "left_press" / "right_press"
geometry_msgs/Point[] points
geometry_msgs/Vector3 normal
float64 friction             # Coulomb coefficient of this contact
