# T-shaped supporting structure on the table in front of Baxter (thesis chapter 6, Task 4, wave
# cutting: "the environment has a t-shaped supporting structure in front of the robot").
#
# Format as in flat_table.yaml (frame `base`; box centre poses and edge lengths in m; surfaces are
# box faces named by their outward normal).
#
# Dimensions (chosen, the thesis gives none): the flat table of flat_table.yaml, and on it a T seen
# from the side: a stem 0.04 m thick (x 0.78 to 0.82), 0.30 m wide, 0.20 m tall (z -0.20 to 0.00),
# carrying a top bar 0.16 m deep (x 0.72 to 0.88), 0.40 m wide, 0.02 m thick (top at z = 0.02).
# A board laid on the bar overhangs it towards and away from the robot, so that cuts can pass
# through the overhangs while the bar supports the board between them.
name: t_shape
description: T-shaped support on the flat table; top bar at z = 0.02 m, x from 0.72 to 0.88 m
boxes:
  - name: table
    pose: {translation: [0.80, 0.0, -0.22]}
    size: [0.60, 1.40, 0.04]
    surfaces:
      - {name: table_top, face: "+z"}
  - name: t_stem
    pose: {translation: [0.80, 0.0, -0.10]}
    size: [0.04, 0.30, 0.20]
  - name: t_bar
    pose: {translation: [0.80, 0.0, 0.01]}
    size: [0.16, 0.40, 0.02]
    surfaces:
      - {name: t_top, face: "+z"}
