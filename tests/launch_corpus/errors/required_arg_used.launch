<launch>
  <arg name="robot"/>
  <param name="robot" value="$(arg robot)"/>
</launch>
