<launch>
  <arg name="constant" value="1"/>
</launch>
