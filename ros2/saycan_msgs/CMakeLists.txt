# The ROS 2 interface package of the saycan service's topics, built with colcon in a ROS 2
# workspace (not by saycan's own build). idl/ros2/saycan_msgs.idl is what rosidl makes of these
# files for DDS, and tests/ros2/check_msgs_idl.py holds the two to each other.
cmake_minimum_required(VERSION 3.8)
project(saycan_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Cancel.msg"
  "msg/DrawerState.msg"
  "msg/Instruction.msg"
  "msg/ObjectPlace.msg"
  "msg/Owner.msg"
  "msg/ScoreRow.msg"
  "msg/ScoreTable.msg"
  "msg/Skill.msg"
  "msg/Skills.msg"
  "msg/Status.msg"
  "msg/World.msg"
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
