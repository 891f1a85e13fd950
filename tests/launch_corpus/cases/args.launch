<launch>
  <arg name="with_default" default="from_default"/>
  <arg name="overridden" default="from_default"/>
  <arg name="constant" value="fixed"/>
  <arg name="required_unused"/>
  <arg name="doc_arg" default="3" doc="documented"/>
  <param name="with_default" value="$(arg with_default)"/>
  <param name="overridden" value="$(arg overridden)"/>
  <param name="constant" value="$(arg constant)"/>
  <param name="doc_arg" value="$(arg doc_arg)"/>
  <arg name="derived" default="$(arg overridden)_derived"/>
  <param name="derived" value="$(arg derived)"/>
</launch>
