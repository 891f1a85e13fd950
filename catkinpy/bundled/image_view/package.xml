<?xml version="1.0"?>
<package format="2">
  <name>image_view</name>
  <version>0.1.0</version>
  <description>
    ROS 1 image_view's image_saver, in Python, shipped with catkinpy: it
    subscribes to `image` and saves frames to files (all of them, or one per
    call of its service ~save).
  </description>
  <maintainer email="catkinpy@users.noreply.github.com">catkinpy</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
</package>
