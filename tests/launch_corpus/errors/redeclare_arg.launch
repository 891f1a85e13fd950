<launch>
  <arg name="x" default="1"/>
  <arg name="x" default="2"/>
</launch>
