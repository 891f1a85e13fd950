"""ROS 1 roslaunch XML → a launch plan (loader, substitutions, typing) and the
inspection output of `catkinpy launch --nodes/--args/--dump-params/--files`.

Loading a file never starts a process; `load_launch` returns a LaunchPlan.
"""
