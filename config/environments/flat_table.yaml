# Flat table in front of Baxter (thesis chapter 6, Tasks 1 and 3: "the environment has a flat
# surface in front of the robot").
#
# Loaded by fhrc_core::robot::collision::Environment::from_yaml_str; unknown keys are errors.
# Frame: Baxter `base` (z up, x forward). Every box: `pose` of its centre (translation [x, y, z] m,
# rotation quaternion [x, y, z, w], default identity) and `size` (edge lengths along its x, y, z, m).
# Each surface is a face of its box named by its outward normal in the box frame (+x ... -z); the
# contact planner places the object on these.
#
# Dimensions (chosen, the thesis gives none): the top is 0.72 m above the floor (the pedestal's feet
# are at z = -0.92 in `base`), i.e. at z = -0.20, 0.04 m thick, 0.60 m deep from x = 0.50 to 1.10 m
# and 1.40 m wide, centred on the robot. Legs are left out: the arms cannot reach under the top
# without passing through it or its near edge, which is modelled.
name: flat_table
description: flat table top at z = -0.20 m, x from 0.50 to 1.10 m, 1.40 m wide
boxes:
  - name: table
    pose: {translation: [0.80, 0.0, -0.22]}
    size: [0.60, 1.40, 0.04]
    surfaces:
      - {name: table_top, face: "+z"}
