# Task 3 of thesis 6.4 (Fig. 6.1): 4 drillings, 4 peg inserts, 4 leg inserts, 4 drillings, 4 peg inserts.
pattern: chair_assembly
description: chair assembly
