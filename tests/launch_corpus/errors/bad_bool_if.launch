<launch>
  <param name="p" value="1" if="yes"/>
</launch>
