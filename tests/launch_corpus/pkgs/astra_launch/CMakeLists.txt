cmake_minimum_required(VERSION 3.0.2)
project(astra_launch)
find_package(catkin REQUIRED)
catkin_package()
