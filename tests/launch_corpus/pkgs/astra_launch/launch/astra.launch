<launch>
  <node pkg="astra_launch" type="camera_node" name="camera" ns="camera" output="screen">
    <param name="width" value="640"/>
    <param name="height" value="480"/>
    <param name="rate" value="30.0"/>
  </node>
</launch>
