<?xml version="1.0"?>
<!-- MORF hexapod (Thor & Manoonpong) with simple collision shapes. Joint zero positions, axes and
     the reasons for every size are in docs/simulation.md; clamps and servo limits in morf.json. -->
<robot name="morf">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.4"/>
      <inertia ixx="0.0037" ixy="0" ixz="0" iyy="0.0272" iyz="0" izz="0.02834"/>
    </inertial>
    <collision name="body">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.36 0.11 0.08"/></geometry>
    </collision>
    <collision name="head">
      <origin xyz="0.21 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.06 0.08 0.06"/></geometry>
    </collision>
  </link>
  <link name="coxa0">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="2.33333e-05" iyz="0" izz="2.33333e-05"/>
    </inertial>
    <collision name="coxa">
      <origin xyz="0.02 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="femur0">
    <inertial>
      <origin xyz="0 0 -0.0375" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="6.3e-05" ixy="0" ixz="0" iyy="6.3e-05" iyz="0" izz="1.35e-05"/>
    </inertial>
    <collision name="femur">
      <origin xyz="0 0 -0.0375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.075"/></geometry>
    </collision>
  </link>
  <link name="tibia0">
    <inertial>
      <origin xyz="-0.0675 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="0.0001235" iyz="0" izz="0.0001235"/>
    </inertial>
    <collision name="shank">
      <origin xyz="-0.0615 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.01" length="0.123"/></geometry>
    </collision>
    <collision name="foot">
      <origin xyz="-0.123 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="BC0" type="revolute">
    <parent link="body"/>
    <child link="coxa0"/>
    <origin xyz="0.14 0.02 -0.01" rpy="0 0 1.22173048"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" effort="4.1" velocity="4.8"/>
  </joint>
  <joint name="CF0" type="revolute">
    <parent link="coxa0"/>
    <child link="femur0"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5708" upper="2.618" effort="4.1" velocity="4.8"/>
  </joint>
  <joint name="FT0" type="revolute">
    <parent link="femur0"/>
    <child link="tibia0"/>
    <origin xyz="0 0 -0.075" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="0.1745" effort="4.1" velocity="4.8"/>
  </joint>
  <link name="coxa1">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="2.33333e-05" iyz="0" izz="2.33333e-05"/>
    </inertial>
    <collision name="coxa">
      <origin xyz="0.02 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="femur1">
    <inertial>
      <origin xyz="0 0 -0.0375" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="6.3e-05" ixy="0" ixz="0" iyy="6.3e-05" iyz="0" izz="1.35e-05"/>
    </inertial>
    <collision name="femur">
      <origin xyz="0 0 -0.0375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.075"/></geometry>
    </collision>
  </link>
  <link name="tibia1">
    <inertial>
      <origin xyz="-0.0675 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="0.0001235" iyz="0" izz="0.0001235"/>
    </inertial>
    <collision name="shank">
      <origin xyz="-0.0615 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.01" length="0.123"/></geometry>
    </collision>
    <collision name="foot">
      <origin xyz="-0.123 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="BC1" type="revolute">
    <parent link="body"/>
    <child link="coxa1"/>
    <origin xyz="0 0.02 -0.01" rpy="0 0 1.57079633"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" effort="4.1" velocity="4.8"/>
  </joint>
  <joint name="CF1" type="revolute">
    <parent link="coxa1"/>
    <child link="femur1"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5708" upper="2.618" effort="4.1" velocity="4.8"/>
  </joint>
  <joint name="FT1" type="revolute">
    <parent link="femur1"/>
    <child link="tibia1"/>
    <origin xyz="0 0 -0.075" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="0.1745" effort="4.1" velocity="4.8"/>
  </joint>
  <link name="coxa2">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="2.33333e-05" iyz="0" izz="2.33333e-05"/>
    </inertial>
    <collision name="coxa">
      <origin xyz="0.02 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="femur2">
    <inertial>
      <origin xyz="0 0 -0.0375" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="6.3e-05" ixy="0" ixz="0" iyy="6.3e-05" iyz="0" izz="1.35e-05"/>
    </inertial>
    <collision name="femur">
      <origin xyz="0 0 -0.0375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.075"/></geometry>
    </collision>
  </link>
  <link name="tibia2">
    <inertial>
      <origin xyz="-0.0675 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="0.0001235" iyz="0" izz="0.0001235"/>
    </inertial>
    <collision name="shank">
      <origin xyz="-0.0615 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.01" length="0.123"/></geometry>
    </collision>
    <collision name="foot">
      <origin xyz="-0.123 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="BC2" type="revolute">
    <parent link="body"/>
    <child link="coxa2"/>
    <origin xyz="-0.14 0.02 -0.01" rpy="0 0 1.91986218"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" effort="4.1" velocity="4.8"/>
  </joint>
  <joint name="CF2" type="revolute">
    <parent link="coxa2"/>
    <child link="femur2"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5708" upper="2.618" effort="4.1" velocity="4.8"/>
  </joint>
  <joint name="FT2" type="revolute">
    <parent link="femur2"/>
    <child link="tibia2"/>
    <origin xyz="0 0 -0.075" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="0.1745" effort="4.1" velocity="4.8"/>
  </joint>
  <link name="coxa3">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="2.33333e-05" iyz="0" izz="2.33333e-05"/>
    </inertial>
    <collision name="coxa">
      <origin xyz="0.02 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="femur3">
    <inertial>
      <origin xyz="0 0 -0.0375" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="6.3e-05" ixy="0" ixz="0" iyy="6.3e-05" iyz="0" izz="1.35e-05"/>
    </inertial>
    <collision name="femur">
      <origin xyz="0 0 -0.0375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.075"/></geometry>
    </collision>
  </link>
  <link name="tibia3">
    <inertial>
      <origin xyz="-0.0675 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="0.0001235" iyz="0" izz="0.0001235"/>
    </inertial>
    <collision name="shank">
      <origin xyz="-0.0615 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.01" length="0.123"/></geometry>
    </collision>
    <collision name="foot">
      <origin xyz="-0.123 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="BC3" type="revolute">
    <parent link="body"/>
    <child link="coxa3"/>
    <origin xyz="0.14 -0.02 -0.01" rpy="0 0 -1.22173048"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" effort="4.1" velocity="4.8"/>
  </joint>
  <joint name="CF3" type="revolute">
    <parent link="coxa3"/>
    <child link="femur3"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5708" upper="2.618" effort="4.1" velocity="4.8"/>
  </joint>
  <joint name="FT3" type="revolute">
    <parent link="femur3"/>
    <child link="tibia3"/>
    <origin xyz="0 0 -0.075" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="0.1745" effort="4.1" velocity="4.8"/>
  </joint>
  <link name="coxa4">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="2.33333e-05" iyz="0" izz="2.33333e-05"/>
    </inertial>
    <collision name="coxa">
      <origin xyz="0.02 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="femur4">
    <inertial>
      <origin xyz="0 0 -0.0375" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="6.3e-05" ixy="0" ixz="0" iyy="6.3e-05" iyz="0" izz="1.35e-05"/>
    </inertial>
    <collision name="femur">
      <origin xyz="0 0 -0.0375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.075"/></geometry>
    </collision>
  </link>
  <link name="tibia4">
    <inertial>
      <origin xyz="-0.0675 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="0.0001235" iyz="0" izz="0.0001235"/>
    </inertial>
    <collision name="shank">
      <origin xyz="-0.0615 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.01" length="0.123"/></geometry>
    </collision>
    <collision name="foot">
      <origin xyz="-0.123 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="BC4" type="revolute">
    <parent link="body"/>
    <child link="coxa4"/>
    <origin xyz="0 -0.02 -0.01" rpy="0 0 -1.57079633"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" effort="4.1" velocity="4.8"/>
  </joint>
  <joint name="CF4" type="revolute">
    <parent link="coxa4"/>
    <child link="femur4"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5708" upper="2.618" effort="4.1" velocity="4.8"/>
  </joint>
  <joint name="FT4" type="revolute">
    <parent link="femur4"/>
    <child link="tibia4"/>
    <origin xyz="0 0 -0.075" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="0.1745" effort="4.1" velocity="4.8"/>
  </joint>
  <link name="coxa5">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="2.33333e-05" iyz="0" izz="2.33333e-05"/>
    </inertial>
    <collision name="coxa">
      <origin xyz="0.02 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="femur5">
    <inertial>
      <origin xyz="0 0 -0.0375" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="6.3e-05" ixy="0" ixz="0" iyy="6.3e-05" iyz="0" izz="1.35e-05"/>
    </inertial>
    <collision name="femur">
      <origin xyz="0 0 -0.0375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.075"/></geometry>
    </collision>
  </link>
  <link name="tibia5">
    <inertial>
      <origin xyz="-0.0675 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="0.0001235" iyz="0" izz="0.0001235"/>
    </inertial>
    <collision name="shank">
      <origin xyz="-0.0615 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.01" length="0.123"/></geometry>
    </collision>
    <collision name="foot">
      <origin xyz="-0.123 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="BC5" type="revolute">
    <parent link="body"/>
    <child link="coxa5"/>
    <origin xyz="-0.14 -0.02 -0.01" rpy="0 0 -1.91986218"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" effort="4.1" velocity="4.8"/>
  </joint>
  <joint name="CF5" type="revolute">
    <parent link="coxa5"/>
    <child link="femur5"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5708" upper="2.618" effort="4.1" velocity="4.8"/>
  </joint>
  <joint name="FT5" type="revolute">
    <parent link="femur5"/>
    <child link="tibia5"/>
    <origin xyz="0 0 -0.075" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="0.1745" effort="4.1" velocity="4.8"/>
  </joint>
</robot>
