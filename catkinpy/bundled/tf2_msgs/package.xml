<?xml version="1.0"?>
<package format="2">
  <name>tf2_msgs</name>
  <version>0.36.0</version>
  <description>
    ros2/geometry2's tf2_msgs, its TFMessage only (the type of /tf and
    /tf_static), which the ROS 2 wheels do not ship. catkinpy builds it
    from msg/TFMessage.msg, once, into its cache (~/.cache/catkinpy/) the
    first time the simulated ROSbot starts; nodes and `catkinpy topic` find
    it there. See catkinpy/interfaces/bundled_cache.py.
  </description>
  <maintainer email="catkinpy@users.noreply.github.com">catkinpy</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>builtin_interfaces</depend>
  <depend>geometry_msgs</depend>
</package>
