<launch>
  <include file="$(dirname)/../cases/inc/child.launch">
    <arg name="count" value="1"/>
    <arg name="extra" value="2"/>
  </include>
</launch>
