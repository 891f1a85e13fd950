<launch>
  <include file="$(dirname)/no_such_file.launch"/>
</launch>
