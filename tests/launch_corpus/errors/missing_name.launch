<launch>
  <node pkg="demo_pkg" type="talker"/>
</launch>
