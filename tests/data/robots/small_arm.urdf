<?xml version="1.0"?>
<!-- A small arm for the loader tests: every joint type the loader takes, a mimic joint, a
     package:// mesh with an upper-case extension in a folder named differently from its package,
     a scaled OBJ, a binary STL, primitives, and a missing visual mesh (a warning). -->
<robot name="small_arm">
  <link name="base">
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <link name="link1">
    <collision>
      <origin xyz="0 0 0.25"/>
      <geometry><mesh filename="package://fixture_meshes/meshes/CUBE.STL" scale="0.1 0.1 0.5"/></geometry>
    </collision>
    <visual><geometry><mesh filename="meshes/link1_fine.dae"/></geometry></visual>
  </link>
  <link name="link2">
    <collision><origin xyz="0.2 0 0"/><geometry><mesh filename="cube_mm.obj" scale="0.0004 0.0001 0.0001"/></geometry></collision>
  </link>
  <link name="slider">
    <collision><geometry><mesh filename="cube_binary.stl" scale="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <link name="wrist">
    <collision><geometry><cylinder radius="0.03" length="0.1"/></geometry></collision>
  </link>
  <link name="tool"/>
  <link name="finger_a">
    <collision><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <link name="finger_b">
    <collision><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1.5"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0.5" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 2"/>
    <limit lower="-1" upper="1.5" effort="10" velocity="1.5"/>
  </joint>
  <joint name="j3" type="prismatic">
    <parent link="link2"/><child link="slider"/>
    <origin xyz="0.4 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.2" effort="10" velocity="0.5"/>
  </joint>
  <joint name="j4" type="continuous">
    <parent link="slider"/><child link="wrist"/>
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="wrist"/><child link="tool"/>
    <origin xyz="0 0 0.1"/>
  </joint>
  <joint name="finger_a_joint" type="prismatic">
    <parent link="tool"/><child link="finger_a"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.05" effort="1" velocity="0.1"/>
  </joint>
  <joint name="finger_b_joint" type="prismatic">
    <parent link="tool"/><child link="finger_b"/>
    <axis xyz="0 1 0"/><limit lower="-0.05" upper="0" effort="1" velocity="0.1"/>
    <mimic joint="finger_a_joint" multiplier="-1" offset="0"/>
  </joint>
</robot>
