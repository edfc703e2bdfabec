<?xml version="1.0"?>
<!-- locomod "hexa": a large hexapod (about 1.6x MORF), primitive shapes only. Body 0.55 x 0.18 x 0.12 m +
     0.08 m head; legs 0.064 + 0.12 + 0.216 m (to the toe tip). Legs r1..r3 (right, front to hind), l1..l3 (left).
     Joint zeros: every joint 0 = the leg stretched straight out horizontally (hip yaw 0 = lateral for the middle
     legs, 25 deg splayed forward/backward for front/hind). Thigh and knee axes are the hip link's +y, so a
     positive angle tips the outer end DOWN (thigh 90 deg = femur hanging, knee 90 deg = shin at right angles).
     hexa.json maps MORF's controller convention with sign -1 / zero +90 (thigh) and +1 / +90 (knee).
     The foot collision of each shin is named "toe". -->
<robot name="hexa">
  <!-- body box with the head box in front; the inertia is the main box's with the whole mass (head and electronics lumped in) -->
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.0156" ixy="0" ixz="0" iyy="0.10563333" iyz="0" izz="0.11163333"/>
    </inertial>
    <collision name="body">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.55 0.18 0.12"/></geometry>
    </collision>
    <collision name="head">
      <origin xyz="0.315 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.08 0.12 0.08"/></geometry>
    </collision>
  </link>
  <link name="r1_hip_link">
    <inertial>
      <origin xyz="0.032 0 0" rpy="0 0 0"/>
      <mass value="0.16"/>
      <inertia ixx="8.192e-05" ixy="0" ixz="0" iyy="9.5573333e-05" iyz="0" izz="9.5573333e-05"/>
    </inertial>
    <collision name="hip_servo">
      <origin xyz="0.032 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.032" length="0.064"/></geometry>
    </collision>
  </link>
  <link name="r1_thigh_link">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <mass value="0.22"/>
      <inertia ixx="6.336e-05" ixy="0" ixz="0" iyy="0.00029568" iyz="0" izz="0.00029568"/>
    </inertial>
    <collision name="thigh">
      <origin xyz="0.06 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.024" length="0.12"/></geometry>
    </collision>
  </link>
  <link name="r1_shin">
    <inertial>
      <origin xyz="0.0985 0 0" rpy="0 0 0"/>
      <mass value="0.14"/>
      <inertia ixx="1.792e-05" ixy="0" ixz="0" iyy="0.00046173167" iyz="0" izz="0.00046173167"/>
    </inertial>
    <collision name="shin">
      <origin xyz="0.0985 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.016" length="0.197"/></geometry>
    </collision>
    <collision name="toe">
      <origin xyz="0.197 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.019"/></geometry>
    </collision>
  </link>
  <joint name="r1_hip" type="revolute">
    <parent link="torso"/>
    <child link="r1_hip_link"/>
    <origin xyz="0.22 -0.05 -0.015" rpy="0 0 -1.134464"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453293" upper="1.7453293" effort="10.5" velocity="6"/>
  </joint>
  <joint name="r1_thigh" type="revolute">
    <parent link="r1_hip_link"/>
    <child link="r1_thigh_link"/>
    <origin xyz="0.064 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3962634" upper="2.6179939" effort="10.5" velocity="6"/>
  </joint>
  <joint name="r1_knee" type="revolute">
    <parent link="r1_thigh_link"/>
    <child link="r1_shin"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0471976" upper="2.7925268" effort="10.5" velocity="6"/>
  </joint>
  <link name="r2_hip_link">
    <inertial>
      <origin xyz="0.032 0 0" rpy="0 0 0"/>
      <mass value="0.16"/>
      <inertia ixx="8.192e-05" ixy="0" ixz="0" iyy="9.5573333e-05" iyz="0" izz="9.5573333e-05"/>
    </inertial>
    <collision name="hip_servo">
      <origin xyz="0.032 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.032" length="0.064"/></geometry>
    </collision>
  </link>
  <link name="r2_thigh_link">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <mass value="0.22"/>
      <inertia ixx="6.336e-05" ixy="0" ixz="0" iyy="0.00029568" iyz="0" izz="0.00029568"/>
    </inertial>
    <collision name="thigh">
      <origin xyz="0.06 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.024" length="0.12"/></geometry>
    </collision>
  </link>
  <link name="r2_shin">
    <inertial>
      <origin xyz="0.0985 0 0" rpy="0 0 0"/>
      <mass value="0.14"/>
      <inertia ixx="1.792e-05" ixy="0" ixz="0" iyy="0.00046173167" iyz="0" izz="0.00046173167"/>
    </inertial>
    <collision name="shin">
      <origin xyz="0.0985 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.016" length="0.197"/></geometry>
    </collision>
    <collision name="toe">
      <origin xyz="0.197 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.019"/></geometry>
    </collision>
  </link>
  <joint name="r2_hip" type="revolute">
    <parent link="torso"/>
    <child link="r2_hip_link"/>
    <origin xyz="0 -0.05 -0.015" rpy="0 0 -1.5707963"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453293" upper="1.7453293" effort="10.5" velocity="6"/>
  </joint>
  <joint name="r2_thigh" type="revolute">
    <parent link="r2_hip_link"/>
    <child link="r2_thigh_link"/>
    <origin xyz="0.064 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3962634" upper="2.6179939" effort="10.5" velocity="6"/>
  </joint>
  <joint name="r2_knee" type="revolute">
    <parent link="r2_thigh_link"/>
    <child link="r2_shin"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0471976" upper="2.7925268" effort="10.5" velocity="6"/>
  </joint>
  <link name="r3_hip_link">
    <inertial>
      <origin xyz="0.032 0 0" rpy="0 0 0"/>
      <mass value="0.16"/>
      <inertia ixx="8.192e-05" ixy="0" ixz="0" iyy="9.5573333e-05" iyz="0" izz="9.5573333e-05"/>
    </inertial>
    <collision name="hip_servo">
      <origin xyz="0.032 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.032" length="0.064"/></geometry>
    </collision>
  </link>
  <link name="r3_thigh_link">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <mass value="0.22"/>
      <inertia ixx="6.336e-05" ixy="0" ixz="0" iyy="0.00029568" iyz="0" izz="0.00029568"/>
    </inertial>
    <collision name="thigh">
      <origin xyz="0.06 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.024" length="0.12"/></geometry>
    </collision>
  </link>
  <link name="r3_shin">
    <inertial>
      <origin xyz="0.0985 0 0" rpy="0 0 0"/>
      <mass value="0.14"/>
      <inertia ixx="1.792e-05" ixy="0" ixz="0" iyy="0.00046173167" iyz="0" izz="0.00046173167"/>
    </inertial>
    <collision name="shin">
      <origin xyz="0.0985 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.016" length="0.197"/></geometry>
    </collision>
    <collision name="toe">
      <origin xyz="0.197 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.019"/></geometry>
    </collision>
  </link>
  <joint name="r3_hip" type="revolute">
    <parent link="torso"/>
    <child link="r3_hip_link"/>
    <origin xyz="-0.22 -0.05 -0.015" rpy="0 0 -2.0071286"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453293" upper="1.7453293" effort="10.5" velocity="6"/>
  </joint>
  <joint name="r3_thigh" type="revolute">
    <parent link="r3_hip_link"/>
    <child link="r3_thigh_link"/>
    <origin xyz="0.064 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3962634" upper="2.6179939" effort="10.5" velocity="6"/>
  </joint>
  <joint name="r3_knee" type="revolute">
    <parent link="r3_thigh_link"/>
    <child link="r3_shin"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0471976" upper="2.7925268" effort="10.5" velocity="6"/>
  </joint>
  <link name="l1_hip_link">
    <inertial>
      <origin xyz="0.032 0 0" rpy="0 0 0"/>
      <mass value="0.16"/>
      <inertia ixx="8.192e-05" ixy="0" ixz="0" iyy="9.5573333e-05" iyz="0" izz="9.5573333e-05"/>
    </inertial>
    <collision name="hip_servo">
      <origin xyz="0.032 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.032" length="0.064"/></geometry>
    </collision>
  </link>
  <link name="l1_thigh_link">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <mass value="0.22"/>
      <inertia ixx="6.336e-05" ixy="0" ixz="0" iyy="0.00029568" iyz="0" izz="0.00029568"/>
    </inertial>
    <collision name="thigh">
      <origin xyz="0.06 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.024" length="0.12"/></geometry>
    </collision>
  </link>
  <link name="l1_shin">
    <inertial>
      <origin xyz="0.0985 0 0" rpy="0 0 0"/>
      <mass value="0.14"/>
      <inertia ixx="1.792e-05" ixy="0" ixz="0" iyy="0.00046173167" iyz="0" izz="0.00046173167"/>
    </inertial>
    <collision name="shin">
      <origin xyz="0.0985 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.016" length="0.197"/></geometry>
    </collision>
    <collision name="toe">
      <origin xyz="0.197 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.019"/></geometry>
    </collision>
  </link>
  <joint name="l1_hip" type="revolute">
    <parent link="torso"/>
    <child link="l1_hip_link"/>
    <origin xyz="0.22 0.05 -0.015" rpy="0 0 1.134464"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453293" upper="1.7453293" effort="10.5" velocity="6"/>
  </joint>
  <joint name="l1_thigh" type="revolute">
    <parent link="l1_hip_link"/>
    <child link="l1_thigh_link"/>
    <origin xyz="0.064 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3962634" upper="2.6179939" effort="10.5" velocity="6"/>
  </joint>
  <joint name="l1_knee" type="revolute">
    <parent link="l1_thigh_link"/>
    <child link="l1_shin"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0471976" upper="2.7925268" effort="10.5" velocity="6"/>
  </joint>
  <link name="l2_hip_link">
    <inertial>
      <origin xyz="0.032 0 0" rpy="0 0 0"/>
      <mass value="0.16"/>
      <inertia ixx="8.192e-05" ixy="0" ixz="0" iyy="9.5573333e-05" iyz="0" izz="9.5573333e-05"/>
    </inertial>
    <collision name="hip_servo">
      <origin xyz="0.032 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.032" length="0.064"/></geometry>
    </collision>
  </link>
  <link name="l2_thigh_link">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <mass value="0.22"/>
      <inertia ixx="6.336e-05" ixy="0" ixz="0" iyy="0.00029568" iyz="0" izz="0.00029568"/>
    </inertial>
    <collision name="thigh">
      <origin xyz="0.06 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.024" length="0.12"/></geometry>
    </collision>
  </link>
  <link name="l2_shin">
    <inertial>
      <origin xyz="0.0985 0 0" rpy="0 0 0"/>
      <mass value="0.14"/>
      <inertia ixx="1.792e-05" ixy="0" ixz="0" iyy="0.00046173167" iyz="0" izz="0.00046173167"/>
    </inertial>
    <collision name="shin">
      <origin xyz="0.0985 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.016" length="0.197"/></geometry>
    </collision>
    <collision name="toe">
      <origin xyz="0.197 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.019"/></geometry>
    </collision>
  </link>
  <joint name="l2_hip" type="revolute">
    <parent link="torso"/>
    <child link="l2_hip_link"/>
    <origin xyz="0 0.05 -0.015" rpy="0 0 1.5707963"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453293" upper="1.7453293" effort="10.5" velocity="6"/>
  </joint>
  <joint name="l2_thigh" type="revolute">
    <parent link="l2_hip_link"/>
    <child link="l2_thigh_link"/>
    <origin xyz="0.064 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3962634" upper="2.6179939" effort="10.5" velocity="6"/>
  </joint>
  <joint name="l2_knee" type="revolute">
    <parent link="l2_thigh_link"/>
    <child link="l2_shin"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0471976" upper="2.7925268" effort="10.5" velocity="6"/>
  </joint>
  <link name="l3_hip_link">
    <inertial>
      <origin xyz="0.032 0 0" rpy="0 0 0"/>
      <mass value="0.16"/>
      <inertia ixx="8.192e-05" ixy="0" ixz="0" iyy="9.5573333e-05" iyz="0" izz="9.5573333e-05"/>
    </inertial>
    <collision name="hip_servo">
      <origin xyz="0.032 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.032" length="0.064"/></geometry>
    </collision>
  </link>
  <link name="l3_thigh_link">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <mass value="0.22"/>
      <inertia ixx="6.336e-05" ixy="0" ixz="0" iyy="0.00029568" iyz="0" izz="0.00029568"/>
    </inertial>
    <collision name="thigh">
      <origin xyz="0.06 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.024" length="0.12"/></geometry>
    </collision>
  </link>
  <link name="l3_shin">
    <inertial>
      <origin xyz="0.0985 0 0" rpy="0 0 0"/>
      <mass value="0.14"/>
      <inertia ixx="1.792e-05" ixy="0" ixz="0" iyy="0.00046173167" iyz="0" izz="0.00046173167"/>
    </inertial>
    <collision name="shin">
      <origin xyz="0.0985 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.016" length="0.197"/></geometry>
    </collision>
    <collision name="toe">
      <origin xyz="0.197 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.019"/></geometry>
    </collision>
  </link>
  <joint name="l3_hip" type="revolute">
    <parent link="torso"/>
    <child link="l3_hip_link"/>
    <origin xyz="-0.22 0.05 -0.015" rpy="0 0 2.0071286"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453293" upper="1.7453293" effort="10.5" velocity="6"/>
  </joint>
  <joint name="l3_thigh" type="revolute">
    <parent link="l3_hip_link"/>
    <child link="l3_thigh_link"/>
    <origin xyz="0.064 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3962634" upper="2.6179939" effort="10.5" velocity="6"/>
  </joint>
  <joint name="l3_knee" type="revolute">
    <parent link="l3_thigh_link"/>
    <child link="l3_shin"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0471976" upper="2.7925268" effort="10.5" velocity="6"/>
  </joint>
</robot>
