# 40 punctures along two random segments meeting at a point (thesis 5.3.1); the seed picks them.
pattern: v_puncturing
seed: 3
description: V-shaped puncturing
