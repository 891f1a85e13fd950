<launch>
  <arg name="x" default="4"/>
  <arg name="name" default="cam"/>
  <arg name="flag" default="true"/>
  <param name="env" value="$(env HOME)/data"/>
  <param name="optenv_set" value="$(optenv HOME fallback)"/>
  <param name="optenv_unset" value="$(optenv CATKINPY_SURELY_UNSET fallback value)"/>
  <param name="optenv_empty" value="[$(optenv CATKINPY_SURELY_UNSET)]"/>
  <param name="find" value="$(find demo_pkg)/config"/>
  <param name="dirname" value="$(dirname)"/>
  <param name="two_args" value="$(arg name)_$(arg x)"/>
  <param name="dollar_text" value="costs $5"/>
  <param name="eval_math" value="$(eval x * 2 + 1)"/>
  <param name="eval_float" value="$(eval x / 8)"/>
  <param name="eval_arg_call" value="$(eval arg('name') + '_1')"/>
  <param name="eval_bool" value="$(eval flag and x > 3)"/>
  <param name="eval_ifexp" value="$(eval 'big' if x > 10 else 'small')"/>
  <param name="eval_in" value="$(eval name in ['cam', 'lidar'])"/>
  <param name="eval_optenv" value="$(eval optenv('CATKINPY_SURELY_UNSET', 'dflt'))"/>
  <param name="eval_pi" value="$(eval pi > 3)"/>
  <param name="eval_if" value="yes" if="$(eval x == 4)"/>
  <param name="eval_unless" value="yes" unless="$(eval x == 4)"/>
</launch>
