<launch>
  <include file="$(find no_such_pkg)/launch/x.launch"/>
</launch>
