<launch>

<arg name="use_gazebo" default="false"/>

<include unless="$(arg use_gazebo)" file="$(find astra_launch)/launch/astra.launch"/>

<include if="$(arg use_gazebo)" file="$(find rosbot_description)/launch/rosbot.launch"/>

<include file="$(find tutorial_pkg)/launch/tutorial_pkg_node.launch"/>

<include file="$(find tutorial_pkg)/launch/image_saver.launch"/>

</launch>
