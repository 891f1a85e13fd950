<?xml version="1.0"?>
<package format="2">
  <name>rosbot_description</name>
  <version>0.2.0</version>
  <description>
    Stands in for Husarion's ROSbot 2.0 simulation (Gazebo) in catkinpy:
    launch/rosbot.launch starts rosbot_sim, a ROSbot 2.0 in a 2D world of
    coloured walls (worlds/default.yaml): /cmd_vel drives it; it publishes
    /odom, /pose, /joint_states, /battery, /range/*, /scan, /map, /path and
    /camera/rgb/image_raw rendered from where it stands, /tf and /tf_static
    (tf2_msgs, built on first need). `picture` writes
    the world, the robot's path and its last scan as a PNG.
  </description>
  <maintainer email="catkinpy@users.noreply.github.com">catkinpy</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
</package>
