<!--
  The tutorial's image_saver.launch: image_saver saves one frame of
  /camera/rgb/image_raw each time its service /image_saver/save is called.

  Example: catkinpy launch image_view image_saver.launch
           catkinpy service call /image_saver/save
-->
<launch>
  <arg name="image" default="/camera/rgb/image_raw"/>
  <arg name="filename_format" default="$(env HOME)/ros_workspace/image%04d.%s"/>

  <node pkg="image_view" type="image_saver" name="image_saver">
    <param name="save_all_image" value="false"/>
    <param name="filename_format" value="$(arg filename_format)"/>
    <remap from="/image" to="$(arg image)"/>
  </node>
</launch>
