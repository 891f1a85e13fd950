<launch>
  <param name="p" value="$(eval __import__('os').getcwd())"/>
</launch>
