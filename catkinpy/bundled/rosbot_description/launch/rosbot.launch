<!--
  The simulated ROSbot for the tutorial's `use_gazebo:=true` branch.
  catkinpy has no Gazebo: the robot here is its camera, the same simulated
  camera as astra_launch's, publishing /camera/rgb/image_raw.

  Example: catkinpy launch rosbot_description rosbot.launch
-->
<launch>
  <arg name="rate" default="30.0"/>
  <arg name="pattern" default="moving"/>

  <node pkg="astra_launch" type="camera" name="camera" output="screen">
    <param name="rate" value="$(arg rate)"/>
    <param name="pattern" value="$(arg pattern)"/>
  </node>
</launch>
