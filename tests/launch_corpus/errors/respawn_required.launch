<launch>
  <node pkg="demo_pkg" type="talker" name="n" respawn="true" required="true"/>
</launch>
