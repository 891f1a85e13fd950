<launch>
  <node pkg="demo_pkg" type="talker" name="n" colour="red">
    <unknown_child/>
  </node>
  <mystery/>
  <param name="p" value="1" typo="x"/>
</launch>
