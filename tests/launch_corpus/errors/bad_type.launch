<launch>
  <param name="p" type="int" value="abc"/>
</launch>
