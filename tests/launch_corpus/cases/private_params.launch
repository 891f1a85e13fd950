<launch>
  <param name="~scope_private" value="1"/>
  <node pkg="demo_pkg" type="talker" name="first">
    <param name="own" value="a"/>
    <param name="~tilde" value="b"/>
    <param name="scope_private" value="own_wins"/>
  </node>
  <group ns="grp">
    <param name="~group_private" value="2"/>
    <node pkg="demo_pkg" type="talker" name="second"/>
  </group>
  <!-- group_private stayed in the group -->
  <node pkg="demo_pkg" type="talker" name="third"/>
  <param name="~late" value="3"/>
  <node pkg="demo_pkg" type="talker" name="fourth" ns="sub"/>
</launch>
