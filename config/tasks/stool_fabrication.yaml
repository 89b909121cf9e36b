# Task 2 of thesis 6.4 (Fig. 6.6): cut four legs (20 cuts), drill four holes, insert four legs.
pattern: stool_fabrication
description: stool fabrication
