<launch>
  <arg name="rate" default="15"/>
  <rosparam>
    top: 1
    nested: {a: 1.5, b: [1, 2], c: {deep: text}}
  </rosparam>
  <rosparam param="scalar">42</rosparam>
  <rosparam param="list">[a, b]</rosparam>
  <rosparam ns="space">{x: 1}</rosparam>
  <rosparam ns="space" param="y">true</rosparam>
  <rosparam subst_value="true">substituted: $(arg rate)</rosparam>
  <rosparam>not_substituted: $(arg rate)</rosparam>
  <rosparam file="$(dirname)/data/params.yaml" command="load"/>
  <rosparam command="dump" file="/tmp/never_written.yaml"/>
  <rosparam command="delete" param="gone"/>
  <group ns="grp">
    <rosparam>{in_group: 1}</rosparam>
    <node pkg="demo_pkg" type="talker" name="node">
      <rosparam>{private_a: 1, private_b: {c: 2}}</rosparam>
      <rosparam param="private_list">[3, 4]</rosparam>
    </node>
  </group>
  <rosparam></rosparam>
</launch>
