"""Everything that talks to ROS 2. rclpy is imported lazily, inside functions."""
