<launch>
  <arg name="alpha"/>
  <param name="alpha" value="$(arg alpha)"/>
</launch>
