cmake_minimum_required(VERSION 3.0.2)
project(image_view)

find_package(catkin REQUIRED COMPONENTS rclpy sensor_msgs std_srvs)

catkin_package()

# Saves frames of the topic `image`: `catkinpy run image_view image_saver`.
add_executable(image_saver nodes/image_saver.py)

install(DIRECTORY launch/
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/launch
)
