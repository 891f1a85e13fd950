<launch>
  <remap from="image" to="/camera/rgb/image_raw"/>
  <env name="GLOBAL_ENV" value="g"/>
  <node pkg="demo_pkg" type="talker" name="first">
    <remap from="chatter" to="talk"/>
    <env name="NODE_ENV" value="n"/>
  </node>
  <remap from="image" to="/other/image"/>
  <group ns="grp">
    <remap from="scan" to="/base_scan"/>
    <node pkg="demo_pkg" type="talker" name="second" args="--flag value _rate:=5"/>
  </group>
  <node pkg="demo_pkg" type="talker" name="third" launch-prefix="nice -n 5"/>
</launch>
