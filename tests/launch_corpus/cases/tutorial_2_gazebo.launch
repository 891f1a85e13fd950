<launch>
  <include file="$(find tutorial_pkg)/launch/tutorial_2.launch">
    <arg name="use_gazebo" value="true"/>
  </include>
</launch>
