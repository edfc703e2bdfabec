<?xml version="1.0"?>
<!-- locomod "quad": a 12-joint quadruped with sprawled legs (yaw hip, femur, tibia), primitive shapes only.
     Body 0.30 x 0.14 x 0.07 m + 0.04 m head; legs 0.04 + 0.08 + 0.14 m (to the foot tip).
     Joint zeros as MORF: yaw 0 = coxa 30 deg splayed forward (front) / backward (hind) of lateral, femur 0 =
     hanging straight down, +femur lifts it outward; tibia 0 = perpendicular to the femur pointing toward the body
     (horizontal when the femur hangs), -tibia opens the knee. Collision elements are deliberately unnamed: the
     foot is the lowest collision shape of the shank link. Clamps and servo in quad.json. -->
<robot name="quad">
  <!-- body box with the head box in front; the inertia is the main box's with the whole mass (head and electronics lumped in) -->
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.0032666667" ixy="0" ixz="0" iyy="0.012653333" iyz="0" izz="0.014613333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.14 0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.17 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.04 0.07 0.05"/></geometry>
    </collision>
  </link>
  <link name="lf_coxa">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="1.8e-05" ixy="0" ixz="0" iyy="2.1e-05" iyz="0" izz="2.1e-05"/>
    </inertial>
    <collision>
      <origin xyz="0.02 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="lf_thigh">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="7.075e-05" ixy="0" ixz="0" iyy="7.075e-05" iyz="0" izz="1.35e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="lf_shank">
    <inertial>
      <origin xyz="-0.0635 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="0.00010952667" iyz="0" izz="0.00010952667"/>
    </inertial>
    <collision>
      <origin xyz="-0.0635 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.01" length="0.127"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.127 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.013"/></geometry>
    </collision>
  </link>
  <joint name="lf_yaw" type="revolute">
    <parent link="body"/>
    <child link="lf_coxa"/>
    <origin xyz="0.11 0.04 -0.01" rpy="0 0 1.0471976"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="5.1" velocity="4.8"/>
  </joint>
  <joint name="lf_femur" type="revolute">
    <parent link="lf_coxa"/>
    <child link="lf_thigh"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5707963" upper="2.6179939" effort="5.1" velocity="4.8"/>
  </joint>
  <joint name="lf_tibia" type="revolute">
    <parent link="lf_thigh"/>
    <child link="lf_shank"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1415927" upper="0.17453293" effort="5.1" velocity="4.8"/>
  </joint>
  <link name="rf_coxa">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="1.8e-05" ixy="0" ixz="0" iyy="2.1e-05" iyz="0" izz="2.1e-05"/>
    </inertial>
    <collision>
      <origin xyz="0.02 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="rf_thigh">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="7.075e-05" ixy="0" ixz="0" iyy="7.075e-05" iyz="0" izz="1.35e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="rf_shank">
    <inertial>
      <origin xyz="-0.0635 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="0.00010952667" iyz="0" izz="0.00010952667"/>
    </inertial>
    <collision>
      <origin xyz="-0.0635 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.01" length="0.127"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.127 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.013"/></geometry>
    </collision>
  </link>
  <joint name="rf_yaw" type="revolute">
    <parent link="body"/>
    <child link="rf_coxa"/>
    <origin xyz="0.11 -0.04 -0.01" rpy="0 0 -1.0471976"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="5.1" velocity="4.8"/>
  </joint>
  <joint name="rf_femur" type="revolute">
    <parent link="rf_coxa"/>
    <child link="rf_thigh"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5707963" upper="2.6179939" effort="5.1" velocity="4.8"/>
  </joint>
  <joint name="rf_tibia" type="revolute">
    <parent link="rf_thigh"/>
    <child link="rf_shank"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1415927" upper="0.17453293" effort="5.1" velocity="4.8"/>
  </joint>
  <link name="lh_coxa">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="1.8e-05" ixy="0" ixz="0" iyy="2.1e-05" iyz="0" izz="2.1e-05"/>
    </inertial>
    <collision>
      <origin xyz="0.02 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="lh_thigh">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="7.075e-05" ixy="0" ixz="0" iyy="7.075e-05" iyz="0" izz="1.35e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="lh_shank">
    <inertial>
      <origin xyz="-0.0635 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="0.00010952667" iyz="0" izz="0.00010952667"/>
    </inertial>
    <collision>
      <origin xyz="-0.0635 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.01" length="0.127"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.127 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.013"/></geometry>
    </collision>
  </link>
  <joint name="lh_yaw" type="revolute">
    <parent link="body"/>
    <child link="lh_coxa"/>
    <origin xyz="-0.11 0.04 -0.01" rpy="0 0 2.0943951"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="5.1" velocity="4.8"/>
  </joint>
  <joint name="lh_femur" type="revolute">
    <parent link="lh_coxa"/>
    <child link="lh_thigh"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5707963" upper="2.6179939" effort="5.1" velocity="4.8"/>
  </joint>
  <joint name="lh_tibia" type="revolute">
    <parent link="lh_thigh"/>
    <child link="lh_shank"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1415927" upper="0.17453293" effort="5.1" velocity="4.8"/>
  </joint>
  <link name="rh_coxa">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="1.8e-05" ixy="0" ixz="0" iyy="2.1e-05" iyz="0" izz="2.1e-05"/>
    </inertial>
    <collision>
      <origin xyz="0.02 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="rh_thigh">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="7.075e-05" ixy="0" ixz="0" iyy="7.075e-05" iyz="0" izz="1.35e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="rh_shank">
    <inertial>
      <origin xyz="-0.0635 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="0.00010952667" iyz="0" izz="0.00010952667"/>
    </inertial>
    <collision>
      <origin xyz="-0.0635 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.01" length="0.127"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.127 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.013"/></geometry>
    </collision>
  </link>
  <joint name="rh_yaw" type="revolute">
    <parent link="body"/>
    <child link="rh_coxa"/>
    <origin xyz="-0.11 -0.04 -0.01" rpy="0 0 -2.0943951"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="5.1" velocity="4.8"/>
  </joint>
  <joint name="rh_femur" type="revolute">
    <parent link="rh_coxa"/>
    <child link="rh_thigh"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5707963" upper="2.6179939" effort="5.1" velocity="4.8"/>
  </joint>
  <joint name="rh_tibia" type="revolute">
    <parent link="rh_thigh"/>
    <child link="rh_shank"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1415927" upper="0.17453293" effort="5.1" velocity="4.8"/>
  </joint>
</robot>
