<launch>
  <group>
    <arg name="inner" default="1"/>
  </group>
  <param name="p" value="$(arg inner)"/>
</launch>
