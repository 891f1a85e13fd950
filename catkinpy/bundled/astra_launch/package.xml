<?xml version="1.0"?>
<package format="2">
  <name>astra_launch</name>
  <version>0.1.0</version>
  <description>
    A simulated Orbbec Astra camera, shipped with catkinpy: the node camera
    publishes sensor_msgs/Image (rgb8, 640x480, 30 Hz) on /camera/rgb/image_raw,
    with a pattern whose brightness is known, or the images of a folder.
  </description>
  <maintainer email="catkinpy@users.noreply.github.com">catkinpy</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
</package>
