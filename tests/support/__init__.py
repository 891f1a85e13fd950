"""Helpers shared by the tests: ROS domains, supervised processes, graph queries."""
