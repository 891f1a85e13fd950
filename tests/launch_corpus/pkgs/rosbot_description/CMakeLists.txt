cmake_minimum_required(VERSION 3.0.2)
project(rosbot_description)
find_package(catkin REQUIRED)
catkin_package()
