<?xml version="1.0"?><robot name="twoarms">
  <link name="base"><collision><origin xyz="0 0 0.1"/><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="torso"><collision><origin xyz="0 0 0.3"/><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="l1"><collision><origin xyz="0 0.1 0"/><geometry><sphere radius="0.04"/></geometry></collision></link>
  <link name="l2"><collision><origin xyz="0 0 0.1"/><geometry><sphere radius="0.03"/></geometry></collision></link>
  <link name="r1"><collision><origin xyz="0 -0.1 0"/><geometry><sphere radius="0.04"/></geometry></collision></link>
  <link name="r2"><collision><origin xyz="0 0 0.1"/><geometry><sphere radius="0.03"/></geometry></collision></link>
  <link name="r_tool"><collision><origin xyz="0.02 0 0"/><geometry><sphere radius="0.02"/></geometry></collision></link>
  <link name="head"><collision><origin xyz="0.05 0 0.05"/><geometry><sphere radius="0.06"/></geometry></collision></link>
  <link name="camera"/>
  <joint name="torso_fixed" type="fixed"><parent link="base"/><child link="torso"/><origin xyz="0 0 0.2"/></joint>
  <joint name="left_1" type="revolute"><parent link="torso"/><child link="l1"/><origin xyz="0 0.2 0.3"/>
    <axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" velocity="1"/></joint>
  <joint name="left_2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0.2 0" rpy="0.3 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-2" upper="2"/></joint>
  <joint name="right_1" type="continuous"><parent link="torso"/><child link="r1"/><origin xyz="0 -0.2 0.3"/>
    <axis xyz="0 0 1"/></joint>
  <joint name="right_2" type="prismatic"><parent link="r1"/><child link="r2"/><origin xyz="0 -0.2 0"/>
    <axis xyz="0 0 1"/><limit lower="-0.1" upper="0.1"/></joint>
  <joint name="right_tool" type="fixed"><parent link="r2"/><child link="r_tool"/><origin xyz="0 0 0.15"/></joint>
  <joint name="head_pan" type="revolute"><parent link="torso"/><child link="head"/><origin xyz="0 0 0.5"/>
    <axis xyz="0 0 1"/><limit lower="0.2" upper="1"/></joint>
  <joint name="camera_fixed" type="fixed"><parent link="head"/><child link="camera"/></joint>
</robot>
