cmake_minimum_required(VERSION 3.0.2)
project(tf2_msgs)

find_package(catkin REQUIRED COMPONENTS geometry_msgs message_generation)

# Built by catkinpy into its cache on first need, not by a workspace's make.
add_message_files(FILES TFMessage.msg)
generate_messages(DEPENDENCIES geometry_msgs)

catkin_package(CATKIN_DEPENDS geometry_msgs message_runtime)
