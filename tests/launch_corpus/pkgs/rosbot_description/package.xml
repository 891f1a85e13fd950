<?xml version="1.0"?>
<package format="2">
  <name>rosbot_description</name>
  <version>0.0.0</version>
  <description>Test package rosbot_description for the launch corpus</description>
  <maintainer email="test@example.com">test</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
