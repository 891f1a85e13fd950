<launch>
  <param name="p" value="$(env CATKINPY_SURELY_UNSET)"/>
</launch>
