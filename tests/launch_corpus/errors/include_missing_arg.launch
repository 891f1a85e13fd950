<launch>
  <arg name="count" default="3"/>
  <!-- args are not inherited: count must be passed explicitly -->
  <include file="$(dirname)/../cases/inc/child.launch"/>
</launch>
