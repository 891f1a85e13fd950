title: Create a package
checks:
  - workspace_initialised
  - package_exists: tutorial_pkg
  - make_passes
