<launch>
  <arg name="alpha" default="inner_default"/>
  <arg name="beta" default="b_default"/>
  <node pkg="demo_pkg" type="talker" name="inner">
    <param name="alpha" value="$(arg alpha)"/>
    <param name="beta" value="$(arg beta)"/>
  </node>
  <remap from="late" to="/late_target"/>
  <env name="INNER_ENV" value="i"/>
</launch>
