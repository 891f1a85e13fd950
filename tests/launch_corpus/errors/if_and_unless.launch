<launch>
  <param name="p" value="1" if="true" unless="false"/>
</launch>
