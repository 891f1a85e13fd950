<launch>
  <group ns="a">
    <group ns="b">
      <node pkg="demo_pkg" type="talker" name="nested"/>
      <node pkg="demo_pkg" type="talker" name="relative_ns" ns="c"/>
      <node pkg="demo_pkg" type="talker" name="absolute_ns" ns="/top"/>
      <param name="p" value="ab"/>
    </group>
    <group ns="/abs">
      <param name="q" value="abs"/>
    </group>
  </group>
  <node pkg="demo_pkg" type="talker" name="root_node"/>
</launch>
