<launch>
  <arg name="greeting" default="hello"/>
  <arg name="count"/>
  <param name="greeting" value="$(arg greeting)"/>
  <param name="count" value="$(arg count)"/>
  <param name="where" value="$(dirname)"/>
</launch>
