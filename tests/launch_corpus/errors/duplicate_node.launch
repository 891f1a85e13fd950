<launch>
  <node pkg="demo_pkg" type="talker" name="talker"/>
  <group ns="/">
    <node pkg="demo_pkg" type="talker" name="talker"/>
  </group>
</launch>
