<launch>
  <test test-name="t" pkg="demo_pkg" type="talker"/>
</launch>
