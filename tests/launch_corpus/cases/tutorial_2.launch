<launch>
  <!-- the tutorial's tutorial_2.launch, included from a case so the corpus can run it with args -->
  <arg name="use_gazebo" default="false"/>
  <include file="$(find tutorial_pkg)/launch/tutorial_2.launch" pass_all_args="true"/>
</launch>
