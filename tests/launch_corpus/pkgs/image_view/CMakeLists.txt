cmake_minimum_required(VERSION 3.0.2)
project(image_view)
find_package(catkin REQUIRED)
catkin_package()
