<launch>
  <node pkg="demo_pkg" type="talker" name="n" args="$(arg nope)"/>
</launch>
