<launch>
  <param name="p" value="$(foo bar)"/>
</launch>
