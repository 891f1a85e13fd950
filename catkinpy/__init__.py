"""catkinpy: catkin-style workspaces and ROS 1 tooling for Python nodes on ROS 2 Jazzy."""

__version__ = "0.1.0"
