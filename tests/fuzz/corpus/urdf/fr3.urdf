<?xml version="1.0"?>
<!-- Franka Research 3, replan's own collision model. Kinematics (joint frames) and joint
     limits follow Franka's published FR3 parameters (DH table and joint limit table); the
     collision spheres were authored for replan to cover the arm with a few millimetres to
     spare. The gripper is fixed half-open (4 cm per finger). -->
<robot name="fr3">
  <link name="fr3_link0">
    <collision><origin xyz="-0.01 0 0.06"/><geometry><sphere radius="0.095"/></geometry></collision>
    <collision><origin xyz="-0.11 0 0.05"/><geometry><sphere radius="0.07"/></geometry></collision>
    <collision><origin xyz="0 0 0.15"/><geometry><sphere radius="0.075"/></geometry></collision>
  </link>
  <link name="fr3_link1">
    <collision><origin xyz="0 0 -0.235"/><geometry><sphere radius="0.075"/></geometry></collision>
    <collision><origin xyz="0 0 -0.165"/><geometry><sphere radius="0.075"/></geometry></collision>
    <collision><origin xyz="0 0 -0.095"/><geometry><sphere radius="0.07"/></geometry></collision>
    <collision><origin xyz="0 -0.035 -0.02"/><geometry><sphere radius="0.07"/></geometry></collision>
    <collision><origin xyz="0 0.02 0"/><geometry><sphere radius="0.065"/></geometry></collision>
  </link>
  <link name="fr3_link2">
    <collision><origin xyz="0 0 0.035"/><geometry><sphere radius="0.07"/></geometry></collision>
    <collision><origin xyz="0 0 -0.03"/><geometry><sphere radius="0.065"/></geometry></collision>
    <collision><origin xyz="0 -0.08 0"/><geometry><sphere radius="0.065"/></geometry></collision>
    <collision><origin xyz="0 -0.15 0"/><geometry><sphere radius="0.062"/></geometry></collision>
    <collision><origin xyz="0 -0.21 0"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <link name="fr3_link3">
    <collision><origin xyz="0 0 -0.13"/><geometry><sphere radius="0.062"/></geometry></collision>
    <collision><origin xyz="0 0 -0.065"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0.045 0.02 -0.01"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0.0825 0.055 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0.0825 0.005 0"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <link name="fr3_link4">
    <collision><origin xyz="0 0 0.04"/><geometry><sphere radius="0.062"/></geometry></collision>
    <collision><origin xyz="0 0 -0.02"/><geometry><sphere radius="0.062"/></geometry></collision>
    <collision><origin xyz="-0.04 0.065 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="-0.0825 0.11 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="-0.0825 0.165 0"/><geometry><sphere radius="0.055"/></geometry></collision>
  </link>
  <link name="fr3_link5">
    <collision><origin xyz="0 0.035 -0.22"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0 0.04 -0.16"/><geometry><sphere radius="0.055"/></geometry></collision>
    <collision><origin xyz="0 0.05 -0.1"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision><origin xyz="0 0.06 -0.05"/><geometry><sphere radius="0.045"/></geometry></collision>
  </link>
  <link name="fr3_link6">
    <collision><origin xyz="0 0 -0.01"/><geometry><sphere radius="0.065"/></geometry></collision>
    <collision><origin xyz="0 0 0.04"/><geometry><sphere radius="0.055"/></geometry></collision>
    <collision><origin xyz="0.06 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0.088 0.03 0"/><geometry><sphere radius="0.058"/></geometry></collision>
  </link>
  <link name="fr3_link7">
    <collision><origin xyz="0 0 0.02"/><geometry><sphere radius="0.045"/></geometry></collision>
    <collision><origin xyz="0 0 0.06"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision><origin xyz="0.035 0.035 0.075"/><geometry><sphere radius="0.035"/></geometry></collision>
  </link>
  <link name="fr3_link8">
  </link>
  <link name="fr3_hand">
    <collision><origin xyz="0 -0.075 0.02"/><geometry><sphere radius="0.034"/></geometry></collision>
    <collision><origin xyz="0 -0.038 0.02"/><geometry><sphere radius="0.034"/></geometry></collision>
    <collision><origin xyz="0 0 0.02"/><geometry><sphere radius="0.034"/></geometry></collision>
    <collision><origin xyz="0 0.038 0.02"/><geometry><sphere radius="0.034"/></geometry></collision>
    <collision><origin xyz="0 0.075 0.02"/><geometry><sphere radius="0.034"/></geometry></collision>
    <collision><origin xyz="0 -0.075 0.05"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="0 -0.038 0.05"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="0 0 0.05"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="0 0.038 0.05"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="0 0.075 0.05"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <link name="fr3_leftfinger">
    <collision><origin xyz="0 0.012 0.018"/><geometry><sphere radius="0.014"/></geometry></collision>
    <collision><origin xyz="0 0.008 0.042"/><geometry><sphere radius="0.012"/></geometry></collision>
  </link>
  <link name="fr3_rightfinger">
    <collision><origin xyz="0 0.012 0.018"/><geometry><sphere radius="0.014"/></geometry></collision>
    <collision><origin xyz="0 0.008 0.042"/><geometry><sphere radius="0.012"/></geometry></collision>
  </link>
  <link name="fr3_hand_tcp">
  </link>
  <joint name="fr3_joint1" type="revolute">
    <parent link="fr3_link0"/><child link="fr3_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.7437" upper="2.7437" effort="87" velocity="2.62"/>
  </joint>
  <joint name="fr3_joint2" type="revolute">
    <parent link="fr3_link1"/><child link="fr3_link2"/>
    <origin xyz="0 0 0" rpy="-1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.7837" upper="1.7837" effort="87" velocity="2.62"/>
  </joint>
  <joint name="fr3_joint3" type="revolute">
    <parent link="fr3_link2"/><child link="fr3_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.9007" upper="2.9007" effort="87" velocity="2.62"/>
  </joint>
  <joint name="fr3_joint4" type="revolute">
    <parent link="fr3_link3"/><child link="fr3_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0421" upper="-0.1518" effort="87" velocity="2.62"/>
  </joint>
  <joint name="fr3_joint5" type="revolute">
    <parent link="fr3_link4"/><child link="fr3_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8065" upper="2.8065" effort="12" velocity="5.26"/>
  </joint>
  <joint name="fr3_joint6" type="revolute">
    <parent link="fr3_link5"/><child link="fr3_link6"/>
    <origin xyz="0 0 0" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit lower="0.5445" upper="4.5169" effort="12" velocity="4.18"/>
  </joint>
  <joint name="fr3_joint7" type="revolute">
    <parent link="fr3_link6"/><child link="fr3_link7"/>
    <origin xyz="0.088 0 0" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0159" upper="3.0159" effort="12" velocity="5.26"/>
  </joint>
  <joint name="fr3_joint8" type="fixed">
    <parent link="fr3_link7"/><child link="fr3_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <joint name="fr3_hand_joint" type="fixed">
    <parent link="fr3_link8"/><child link="fr3_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981634"/>
  </joint>
  <joint name="fr3_finger_joint1" type="fixed">
    <parent link="fr3_hand"/><child link="fr3_leftfinger"/>
    <origin xyz="0 0.04 0.0584" rpy="0 0 0"/>
  </joint>
  <joint name="fr3_finger_joint2" type="fixed">
    <parent link="fr3_hand"/><child link="fr3_rightfinger"/>
    <origin xyz="0 -0.04 0.0584" rpy="0 0 3.141592654"/>
  </joint>
  <joint name="fr3_hand_tcp_joint" type="fixed">
    <parent link="fr3_hand"/><child link="fr3_hand_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
</robot>
