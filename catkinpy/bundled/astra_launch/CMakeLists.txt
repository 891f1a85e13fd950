cmake_minimum_required(VERSION 3.0.2)
project(astra_launch)

find_package(catkin REQUIRED COMPONENTS rclpy sensor_msgs)

catkin_package()

# The simulated camera: `catkinpy run astra_launch camera`.
add_executable(camera nodes/camera.py)

install(DIRECTORY launch/
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/launch
)
