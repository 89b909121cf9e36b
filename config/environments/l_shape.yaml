# L-shaped structure on the table in front of Baxter (thesis chapter 6, Task 2, stool fabricating:
# "the environment has an L-shaped structure in front of the robot").
#
# Format as in flat_table.yaml (frame `base`; box centre poses and edge lengths in m; surfaces are
# box faces named by their outward normal).
#
# Dimensions (chosen, the thesis gives none): the flat table of flat_table.yaml, and on it an L seen
# from the side: a horizontal plate 0.30 m deep (x 0.60 to 0.90), 0.50 m wide, 0.03 m thick, and at
# its far end an upright plate 0.03 m thick (x 0.90 to 0.93) rising 0.30 m above the table top
# (z -0.20 to 0.10). The object can rest on the horizontal plate and lean or be pressed against the
# upright's front face (normal -x, towards the robot), giving two contact directions.
name: l_shape
description: L-shaped fixture on the flat table; horizontal plate top at z = -0.17 m, upright face at x = 0.90 m
boxes:
  - name: table
    pose: {translation: [0.80, 0.0, -0.22]}
    size: [0.60, 1.40, 0.04]
    surfaces:
      - {name: table_top, face: "+z"}
  - name: l_horizontal_plate
    pose: {translation: [0.75, 0.0, -0.185]}
    size: [0.30, 0.50, 0.03]
    surfaces:
      - {name: l_horizontal, face: "+z"}
  - name: l_upright_plate
    pose: {translation: [0.915, 0.0, -0.05]}
    size: [0.03, 0.50, 0.30]
    surfaces:
      - {name: l_vertical, face: "-x"}
      - {name: l_upright_top, face: "+z"}
