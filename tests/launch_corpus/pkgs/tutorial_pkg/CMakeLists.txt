cmake_minimum_required(VERSION 3.0.2)
project(tutorial_pkg)
find_package(catkin REQUIRED)
catkin_package()
