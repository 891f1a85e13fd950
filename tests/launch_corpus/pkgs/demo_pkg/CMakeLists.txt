cmake_minimum_required(VERSION 3.0.2)
project(demo_pkg)
find_package(catkin REQUIRED)
catkin_package()
