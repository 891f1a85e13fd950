<?xml version="1.0"?>
<!-- generated from catkinpy/templates/package.xml.j2 -->
<package format="2">
  <name>tutorial_pkg</name>
  <version>0.0.0</version>
  <description>The tutorial_pkg package</description>

  <!-- One maintainer tag required, multiple allowed, one person per tag -->
  <!-- Example:  -->
  <!-- <maintainer email="jane.doe@example.com">Jane Doe</maintainer> -->
  <maintainer email="ada@example.com">Ada Lovelace</maintainer>


  <!-- One license tag required, multiple allowed, one license per tag -->
  <!-- Commonly used license strings: -->
  <!--   BSD, MIT, Boost Software License, GPLv2, GPLv3, LGPLv2.1, LGPLv3 -->
  <license>TODO</license>


  <!-- Url tags are optional, but multiple are allowed, one per tag -->
  <!-- Optional attribute type can be: website, bugtracker, or repository -->
  <!-- Example: -->
  <!-- <url type="website">http://wiki.ros.org/tutorial_pkg</url> -->


  <!-- Author tags are optional, multiple are allowed, one per tag -->
  <!-- Authors do not have to be maintainers, but could be -->
  <!-- Example: -->
  <!-- <author email="jane.doe@example.com">Jane Doe</author> -->
  <author email="ada@example.com">Ada Lovelace</author>


  <!-- The *depend tags are used to specify dependencies -->
  <!-- Dependencies can be catkin packages, ROS 2 Python packages or system dependencies -->
  <!-- catkinpy nodes are Python on ROS 2: depend on rclpy, not on roscpp or rospy -->
  <!-- Examples: -->
  <!-- Use depend as a shortcut for packages that are both build and exec dependencies -->
  <!--   <depend>rclpy</depend> -->
  <!--   Note that this is equivalent to the following: -->
  <!--   <build_depend>rclpy</build_depend> -->
  <!--   <exec_depend>rclpy</exec_depend> -->
  <!-- Use build_depend for packages you need at build time: -->
  <!--   <build_depend>std_msgs</build_depend> -->
  <!-- Use build_export_depend for packages you need in order to build against this package: -->
  <!--   <build_export_depend>std_msgs</build_export_depend> -->
  <!-- Use buildtool_depend for build tool packages: -->
  <!--   <buildtool_depend>catkin</buildtool_depend> -->
  <!-- Use exec_depend for packages you need at runtime (e.g. message packages your nodes import): -->
  <!--   <exec_depend>sensor_msgs</exec_depend> -->
  <!-- Use test_depend for packages you need only for testing: -->
  <!--   <test_depend>python3-pytest</test_depend> -->
  <!-- Use doc_depend for packages you need only for building documentation: -->
  <!--   <doc_depend>python3-sphinx</doc_depend> -->
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>rclpy</build_depend>
  <build_export_depend>rclpy</build_export_depend>
  <exec_depend>rclpy</exec_depend>


  <!-- The export tag contains other, unspecified, tags -->
  <export>
    <!-- Other tools can request additional information be placed here -->

  </export>
</package>
