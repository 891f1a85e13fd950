<?xml version="1.0"?>
<package format="2">
  <name>tutorial_pkg</name>
  <version>0.0.0</version>
  <description>Test package tutorial_pkg for the launch corpus</description>
  <maintainer email="test@example.com">test</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
