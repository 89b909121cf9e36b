# Operation models for the conic operation model (thesis section 4.1.2, Fig. 4.3).
#
# Each model is given in the operation's tool frame, whose +z is the operation axis, i.e. the
# direction in which the tool pushes on the object:
#   fz            maximum force along the operation axis, N (> 0)
#   fx, fy        force deviations: the semi-axes of the force ellipse at the cone's tip, along
#                 tool x and tool y, N (>= 0)
#   tz            torque about the operation axis, N m (optional, default 0)
#   n_primitives  number nF of primitive forces, i.e. edges of the circumscribed pyramid
#                 (optional, default: default_primitives)
#
# Loaded by fhrc_core::task::OperationLibrary::from_yaml_str; unknown keys are errors. A unit test
# checks that this file equals OperationLibrary::thesis(). "custom" operations have no entry here:
# they must carry their model inline.

# The thesis used nF = 4 primitive forces in all its experiments (section 4.4.2).
default_primitives: 4

models:
  # Measured in the thesis (section 4.4.1, Fig. 4.7(a)): cutting foam boards.
  cutting:
    fz: 45.0
    fx: 4.0
    fy: 6.0
    tz: 0.0
  # Measured in the thesis (section 4.4.1, Fig. 4.7(b)). The drill-bit torque was much smaller than
  # the effect of the drilling forces, so the thesis neglects it: tz = 0.
  drilling:
    fz: 19.0
    fx: 6.0
    fy: 6.0
    tz: 0.0
  # Measured in the thesis (section 4.4.1, Fig. 4.7(c)).
  puncturing:
    fz: 16.0
    fx: 2.0
    fy: 2.0
    tz: 0.0
  # NOT from the thesis: inserting was not measured there. Engineering estimate for pushing a peg
  # or leg by hand into a pre-drilled hole in a foam board: a little more axial force than drilling
  # the hole, with lateral deviations like puncturing. Replace with measured values when available.
  inserting:
    fz: 20.0
    fx: 3.0
    fy: 3.0
    tz: 0.0
