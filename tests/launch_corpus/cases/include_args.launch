<launch>
  <arg name="n" default="7"/>
  <arg name="alpha" default="a"/>
  <arg name="beta" default="b"/>
  <include file="$(dirname)/inc/child.launch" ns="first">
    <arg name="count" value="$(arg n)"/>
  </include>
  <include file="$(dirname)/inc/child.launch" ns="second">
    <arg name="count" value="2"/>
    <arg name="greeting" value="hi"/>
  </include>
  <!-- pass_all_args: beta is passed too and need not be declared -->
  <include file="$(dirname)/inc/takes_all.launch" ns="third" pass_all_args="true"/>
</launch>
