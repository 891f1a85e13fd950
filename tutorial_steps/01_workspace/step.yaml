# The self-check of step 1 (see catkinpy/tutorial/schema.py for the keys).
title: Set up a workspace
checks:
  - workspace_initialised
  - make_passes
