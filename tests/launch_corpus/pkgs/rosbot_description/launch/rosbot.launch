<launch>
  <node pkg="rosbot_description" type="camera_node" name="camera" ns="camera">
    <param name="rate" value="30.0"/>
  </node>
</launch>
