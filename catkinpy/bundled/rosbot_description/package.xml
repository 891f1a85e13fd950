<?xml version="1.0"?>
<package format="2">
  <name>rosbot_description</name>
  <version>0.1.0</version>
  <description>
    Stands in for Husarion's ROSbot 2.0 simulation (Gazebo) in catkinpy:
    launch/rosbot.launch starts the simulated camera of astra_launch, so the
    tutorial's use_gazebo:=true branch publishes /camera/rgb/image_raw too.
  </description>
  <maintainer email="catkinpy@users.noreply.github.com">catkinpy</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>astra_launch</exec_depend>
</package>
