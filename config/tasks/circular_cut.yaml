# The demo task: a circle of 20 cutting operations on a rectangular foam board (thesis Fig. 3.1).
# Publish it with:  fhrc task publish config/tasks/circular_cut.yaml
pattern: circular_cut
description: cut a circular piece out of a board
