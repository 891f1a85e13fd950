<launch>
  <param name="float" value="1.0"/>
  <param name="float_exp" value="1.5e3"/>
  <param name="exp_no_dot" value="1e3"/>
  <param name="int" value="42"/>
  <param name="negative" value="-7"/>
  <param name="underscore_int" value="1_000"/>
  <param name="underscore_float" value="1_0.5"/>
  <param name="padded" value="  12  "/>
  <param name="bool_true" value="true"/>
  <param name="bool_mixed" value="FaLsE"/>
  <param name="yes_is_string" value="yes"/>
  <param name="one_is_int" value="1"/>
  <param name="string" value="hello world"/>
  <param name="empty" value=""/>
  <param name="dotted_string" value="a.b"/>
  <param name="inf" value="inf"/>
  <param name="dot_inf" value=".inf"/>
  <param name="hex" value="0x10"/>
  <param name="typed_str" type="str" value="1.0"/>
  <param name="typed_int" type="int" value="3"/>
  <param name="typed_double" type="double" value="3"/>
  <param name="typed_bool" type="bool" value="1"/>
  <param name="typed_bool_word" type="bool" value="False"/>
  <param name="typed_yaml" type="yaml" value="{a: 1, b: [x, y]}"/>
  <param name="typed_yaml_list" type="yaml" value="[1, 2.5, true]"/>
  <param name="text" textfile="$(dirname)/data/text.txt"/>
  <param name="command" command="echo 5"/>
  <param name="command_str" command="echo hello"/>
  <param name="/absolute/name" value="abs"/>
  <param name="ns/nested" value="nested"/>
</launch>
