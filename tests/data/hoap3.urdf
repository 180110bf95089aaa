<?xml version="1.0"?>
<!-- The HOAP-3-like right arm of ArmModel::hoap3() (core/src/hoap3.cpp) and its collision
     geometry ArmGeometry::hoap3() (collision/include/imitate/collision/arm_geometry.hpp), written
     as URDF for tests/collision/urdf_arm_test.cpp, which loads it and expects both exactly.
     World axes x forward, y left, z up; the base link is the shoulder; at q = 0 the arm hangs
     straight down. The limits are the manual's right-arm limits 1 degree inside, printed with
     17 significant digits from hoap3.cpp's own expression (lo + 1) * pi / 180, (hi - 1) * pi / 180:
     shoulder pitch -91..151, roll -96..1, yaw -91..91, elbow -115..1 degrees. Capsules are
     written as a cylinder with a sphere on each end cap (upper arm r 0.025 over 0.111 m, forearm
     r 0.02 over 0.171 m); the hand is a sphere of r 0.025 about the hand point. -->
<robot name="hoap3_right_arm">
  <link name="shoulder"/>
  <link name="shoulder_pitch_link"/>
  <link name="shoulder_roll_link"/>
  <link name="upper_arm">
    <collision>
      <origin xyz="0 0 -0.0555"/>
      <geometry><cylinder radius="0.025" length="0.111"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.111"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <link name="forearm">
    <collision>
      <origin xyz="0 0 -0.0855"/>
      <geometry><cylinder radius="0.02" length="0.171"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.171"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <link name="hand">
    <collision>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pitch" type="revolute">
    <parent link="shoulder"/>
    <child link="shoulder_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5707963267948966" upper="2.6179938779914944" effort="1" velocity="1"/>
  </joint>
  <joint name="shoulder_roll" type="revolute">
    <parent link="shoulder_pitch_link"/>
    <child link="shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.6580627893946132" upper="0" effort="1" velocity="1"/>
  </joint>
  <joint name="shoulder_yaw" type="revolute">
    <parent link="shoulder_roll_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 -0.111" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.9896753472735358" upper="0" effort="1" velocity="1"/>
  </joint>
  <joint name="hand_point" type="fixed">
    <parent link="forearm"/>
    <child link="hand"/>
    <origin xyz="0 0 -0.171" rpy="0 0 0"/>
  </joint>
</robot>
