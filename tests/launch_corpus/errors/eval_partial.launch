<launch>
  <param name="p" value="x $(eval 1 + 1)"/>
</launch>
