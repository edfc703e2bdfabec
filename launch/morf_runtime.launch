<!-- MORF on the robot: `locomod run` with the controller, the topics of robots/morf.json's deploy
     section (Dynamixel XM430 position controller, T265 odometry, the head's Sharp range sensor).
     Start the drivers first (or alongside); the runtime waits for them, ramps from the measured
     joints to the stance and only then walks.
       ROS_PACKAGE_PATH=$PWD/launch:$ROS_PACKAGE_PATH roslaunch locomod_launch morf_runtime.launch
     Stop: Ctrl-C in the roslaunch terminal (the stance at the speed limit, then the end), or
       rostopic pub -1 /locomod/command std_msgs/String "data: 'stop'" -->
<launch>
  <arg name="controller" default="$(find locomod_launch)/../weights/morf/primitive.json"/>
  <arg name="realtime" default="--realtime"/>
  <arg name="extra" default=""/>
  <node name="locomod_run" pkg="locomod_launch" type="locomod" output="screen" required="true"
        args="run $(arg controller) --robot morf --no-keys $(arg realtime) $(arg extra)"/>
</launch>
