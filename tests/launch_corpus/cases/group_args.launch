<launch>
  <arg name="top" default="top_value"/>
  <group ns="g1">
    <arg name="local" default="in_group"/>
    <param name="local" value="$(arg local)"/>
    <param name="top" value="$(arg top)"/>
  </group>
  <!-- the group's arg stayed in the group: declaring it again here is fine -->
  <arg name="local" default="outside"/>
  <param name="local" value="$(arg local)"/>
</launch>
