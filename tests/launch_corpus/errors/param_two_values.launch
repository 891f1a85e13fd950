<launch>
  <param name="p" value="1" command="echo 2"/>
</launch>
