<launch>
  <param name="if_true" value="1" if="true"/>
  <param name="if_TRUE" value="1" if="TRUE"/>
  <param name="if_1" value="1" if="1"/>
  <param name="if_false" value="1" if="false"/>
  <param name="if_0" value="1" if="0"/>
  <param name="unless_False" value="1" unless="False"/>
  <param name="unless_1" value="1" unless="1"/>
  <group if="false">
    <node pkg="demo_pkg" type="talker" name="skipped_node"/>
  </group>
  <group unless="0" ns="kept">
    <node pkg="demo_pkg" type="talker" name="kept_node"/>
  </group>
  <!-- a skipped include is never read: this file does not exist -->
  <include file="/nonexistent/never_read.launch" if="false"/>
  <node pkg="demo_pkg" type="talker" name="cond_node" unless="false">
    <param name="on" value="1" if="1"/>
    <param name="off" value="1" if="0"/>
  </node>
</launch>
