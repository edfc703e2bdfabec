<?xml version="1.0"?>
<!-- The launch files of locomod's deployment (docs/deploy.md, "Launch files"): a ROS package only
     so that roslaunch finds the `locomod` node wrapper beside them. -->
<package format="2">
  <name>locomod_launch</name>
  <version>1.0.0</version>
  <description>roslaunch files for `locomod run` on a robot and `locomod sim-robot` in the loop</description>
  <maintainer email="locomod@localhost">locomod</maintainer>
  <license>MIT</license>
  <exec_depend>roslaunch</exec_depend>
</package>
