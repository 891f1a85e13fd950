<launch>
  <param name="p" value="$(eval 10**10**10)"/>
</launch>
