<!-- MORF in the loop without hardware: `locomod sim-robot` plays the robot in a scene (the
     primitive course by default) and `locomod run` controls it over the same topics, each its own
     node; roslaunch starts a master when none runs and ends when the simulator does (at the goal).
       ROS_PACKAGE_PATH=$PWD/launch:$ROS_PACKAGE_PATH roslaunch locomod_launch morf_hil.launch seed:=101
     sim-robot's result (metrics, path, link counts) goes to $(arg out). -->
<launch>
  <arg name="scene" default="primitive_course"/>
  <arg name="seed" default="101"/>
  <arg name="controller" default="$(find locomod_launch)/../weights/morf/primitive.json"/>
  <arg name="out" default="/tmp/locomod_hil_$(arg seed).json"/>
  <arg name="sim_extra" default=""/>
  <arg name="run_extra" default=""/>
  <node name="locomod_sim_robot" pkg="locomod_launch" type="locomod" output="screen" required="true"
        args="sim-robot --robot morf --scene $(arg scene) --seed $(arg seed) --stop-runtime --out $(arg out) $(arg sim_extra)"/>
  <node name="locomod_run" pkg="locomod_launch" type="locomod" output="screen"
        args="run $(arg controller) --robot morf --seed $(arg seed) --no-keys --quiet --realtime $(arg run_extra)"/>
</launch>
