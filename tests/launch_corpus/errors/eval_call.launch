<launch>
  <param name="p" value="$(eval open('/etc/passwd'))"/>
</launch>
