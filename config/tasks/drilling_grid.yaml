# A 3 x 3 grid of holes.
pattern: drilling_grid
description: nine holes
