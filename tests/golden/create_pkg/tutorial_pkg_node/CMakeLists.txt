# generated from catkinpy/templates/CMakeLists.txt.j2
cmake_minimum_required(VERSION 3.0.2)
project(tutorial_pkg)

## Compile as C++11, supported in ROS Kinetic and newer
## (catkinpy: Python nodes are not compiled, so this line does nothing either
## way; it is kept so the tutorial's "uncomment it" step can be followed)
# add_compile_options(-std=c++11)

## Find catkin macros and libraries
## if COMPONENTS list like find_package(catkin REQUIRED COMPONENTS xyz)
## is used, also find other catkin packages
find_package(catkin REQUIRED COMPONENTS
  rclpy
)

## The dependencies that count for catkinpy are the *depend tags of
## package.xml: `catkinpy make` checks that each one exists (a package of
## the workspace, a package bundled with catkinpy, or an importable ROS 2
## Python package such as rclpy or std_msgs).

################################################
## Declare ROS messages, services and actions ##
################################################

## catkinpy does not generate messages: use the message and service types
## of the installed ROS 2 packages (std_msgs, sensor_msgs, geometry_msgs,
## nav_msgs, std_srvs, ...). `catkinpy msg show sensor_msgs/Image` shows one.

###################################
## catkin specific configuration ##
###################################
## The catkin_package macro generates cmake config files for your package
## Declare things to be passed to dependent projects
## CATKIN_DEPENDS: catkin_packages dependent projects also need
catkin_package(
#  CATKIN_DEPENDS rclpy
)

###########
## Build ##
###########

## Declare a node (an executable)
## In catkinpy the source is a Python file under src/; `catkinpy make` makes
## it runnable as `catkinpy run tutorial_pkg NAME` (rosrun), with NAME the first
## argument (here ${PROJECT_NAME}_node, i.e. tutorial_pkg_node).
## With catkin_make all packages are built within a single CMake context
## The recommended prefix ensures that target names across packages don't collide
add_executable(${PROJECT_NAME}_node src/tutorial_pkg_node.py)

## Specify libraries to link a library or executable target against
## (catkinpy: Python nodes need no linking, so this does nothing either way;
## it is kept so the tutorial's "uncomment these lines" step can be followed)
# target_link_libraries(${PROJECT_NAME}_node
#   ${catkin_LIBRARIES}
# )

#############
## Install ##
#############

## Mark executable scripts (Python etc.) for installation
## catkinpy also takes the programs given to catkin_install_python as the
## package's executables, named after the file: a call with
## `PROGRAMS scripts/my_python_script` and
## `DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}` makes my_python_script.

## Mark other files for installation (e.g. launch and bag files, etc.)
## catkinpy finds launch files in the launch/ folder of the package:
## `catkinpy launch tutorial_pkg FILE.launch` (roslaunch)
