<launch>
  <node pkg="demo_pkg" type="talker" name="n" output="console"/>
</launch>
