<!--
  catkinpy's simulated Astra camera: sensor_msgs/Image (rgb8) on
  /$(arg camera)/rgb/image_raw, i.e. /camera/rgb/image_raw by default.

  Examples:
    catkinpy launch astra_launch astra.launch
    catkinpy launch astra_launch astra.launch pattern:=constant brightness:=77
    catkinpy launch astra_launch astra.launch folder:=$HOME/Pictures rate:=5
-->
<launch>
  <!-- The node name; the topic lives under it: /camera/rgb/image_raw. -->
  <arg name="camera" default="camera"/>
  <arg name="width" default="640"/>
  <arg name="height" default="480"/>
  <arg name="rate" default="30.0"/>
  <!-- moving: brightness rises and falls (4 s cycle at 30 Hz); constant: every byte is brightness -->
  <arg name="pattern" default="moving"/>
  <arg name="brightness" default="128"/>
  <!-- A folder of .png/.jpg images to play instead of the pattern (empty: none). -->
  <arg name="folder" default=""/>

  <node pkg="astra_launch" type="camera" name="$(arg camera)" output="screen">
    <param name="width" value="$(arg width)"/>
    <param name="height" value="$(arg height)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="pattern" value="$(arg pattern)"/>
    <param name="brightness" value="$(arg brightness)"/>
    <param name="folder" value="$(arg folder)"/>
  </node>
</launch>
