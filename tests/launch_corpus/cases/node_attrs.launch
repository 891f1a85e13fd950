<launch>
  <machine name="local" address="localhost"/>
  <node pkg="demo_pkg" type="talker" name="screen" output="screen" respawn="true" respawn_delay="2.5"/>
  <node pkg="demo_pkg" type="talker" name="needed" required="TRUE" cwd="node" machine="local"/>
  <node pkg="demo_pkg" type="talker" name="cleared" clear_params="true" ns="space">
    <param name="p" value="1"/>
  </node>
</launch>
