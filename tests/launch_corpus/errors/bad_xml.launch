<launch>
  <node pkg="demo_pkg" type="talker" name="n">
</launch>
