<launch>
  <arg name="alpha" default="outer"/>
  <arg name="beta" default="outer_beta"/>
  <param name="~shared" value="from_parent"/>
  <remap from="image" to="/camera/image"/>
  <env name="OUTER_ENV" value="o"/>
  <include file="$(dirname)/inc/scoped.launch" ns="one" pass_all_args="true">
    <arg name="alpha" value="overridden"/>
    <env name="INCLUDE_ENV" value="e"/>
  </include>
  <include file="$(dirname)/inc/scoped.launch" ns="two"/>
  <!-- the included file's remap and env stayed in it -->
  <node pkg="demo_pkg" type="talker" name="after"/>
</launch>
