<?xml version="1.0" ?>
<!--
  fhrc robot model: Baxter with Rethink electric grippers (extended narrow fingers; paddle tips on
  the left, half-round tips on the right), pedestal included.

  Derived from RethinkRobotics/baxter_common (master, commit 6c4b0f375fe4e356a3b12df26ef7c0d5e58df86e):
  baxter_description/urdf/baxter.urdf.xacro flattened with xacro (default arguments). Every link,
  joint, origin, axis, limit, inertial and mimic below is copied unchanged from that flattening, so
  the kinematics, the <side>_gripper frames and the gravity torques are those of upstream (checked
  against Pinocchio by crates/fhrc_core/tests/pinocchio_cross_check.rs).

  Changed from upstream: collision geometry only, so that the model loads without any mesh file
  and every collision shape is a box, cylinder or sphere (visual meshes still name their
  package:// files for viewers that have baxter_description; nothing here needs them).
  Each replaced <collision> carries a comment saying how it was chosen. The method: the upstream
  collision or visual mesh (baxter_description/meshes, rethink_ee_description/meshes at the commit
  above) was placed in its link frame with its <visual> origin, its surface was sampled densely, and
  the primitives were sized to contain every sample (largest miss 0.2 mm, on the half-round tips).

  Upstream notice (BSD-3-Clause), kept as its licence requires:

  Copyright (c) 2013-2015, Rethink Robotics
  All rights reserved.

  Redistribution and use in source and binary forms, with or without
  modification, are permitted provided that the following conditions are met:

  1. Redistributions of source code must retain the above copyright notice,
     this list of conditions and the following disclaimer.
  2. Redistributions in binary form must reproduce the above copyright
     notice, this list of conditions and the following disclaimer in the
     documentation and/or other materials provided with the distribution.
  3. Neither the name of the Rethink Robotics nor the names of its
     contributors may be used to endorse or promote products derived from
     this software without specific prior written permission.

  THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS"
  AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED TO, THE
  IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE
  ARE DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT OWNER OR CONTRIBUTORS BE
  LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL, SPECIAL, EXEMPLARY, OR
  CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT LIMITED TO, PROCUREMENT OF
  SUBSTITUTE GOODS OR SERVICES; LOSS OF USE, DATA, OR PROFITS; OR BUSINESS
  INTERRUPTION) HOWEVER CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN
  CONTRACT, STRICT LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE)
  ARISING IN ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
  POSSIBILITY OF SUCH DAMAGE.
-->
<robot name="baxter">
  <link name="base">
  </link>
  <link name="torso">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/torso/base_link.DAE"/>
      </geometry>
      <material name="darkgray">
        <color rgba=".2 .2 .2 1"/>
      </material>
    </visual>
    <!-- Replaces meshes/torso/base_link_collision.DAE (bounding box x -0.218..0.200, y -0.336..0.335,
         z -0.062..0.875 in this frame) by six primitives that contain it:
         lower body with the base plate and the tube ring around the waist: x -0.218..0.200,
           |y| <= 0.2265, z -0.0615..0.215;
         upper body and chest (front face at x = 0.123): x -0.218..0.123, |y| <= 0.2265, z 0.215..0.620;
         neck (slanted, covered by its box): x -0.171..0.143, |y| <= 0.082, z 0.620..0.715;
         head-pan mount: x -0.100..0.143, |y| <= 0.082, z 0.715..0.876;
         the two shoulder turrets under the s0 joints: vertical cylinders about the s0 axes
           (0.064, +-0.259), radius 0.082, z 0.0535..0.1935. -->
    <collision name="torso_lower_body">
      <origin rpy="0 0 0" xyz="-0.009 0 0.07675"/>
      <geometry>
        <box size="0.418 0.453 0.2765"/>
      </geometry>
    </collision>
    <collision name="torso_upper_body">
      <origin rpy="0 0 0" xyz="-0.0475 0 0.4175"/>
      <geometry>
        <box size="0.341 0.453 0.405"/>
      </geometry>
    </collision>
    <collision name="torso_neck">
      <origin rpy="0 0 0" xyz="-0.014 0 0.6675"/>
      <geometry>
        <box size="0.314 0.164 0.095"/>
      </geometry>
    </collision>
    <collision name="torso_head_mount">
      <origin rpy="0 0 0" xyz="0.0215 0 0.7955"/>
      <geometry>
        <box size="0.243 0.164 0.161"/>
      </geometry>
    </collision>
    <collision name="torso_left_turret">
      <origin rpy="0 0 0" xyz="0.064 0.259 0.1235"/>
      <geometry>
        <cylinder length="0.14" radius="0.082"/>
      </geometry>
    </collision>
    <collision name="torso_right_turret">
      <origin rpy="0 0 0" xyz="0.064 -0.259 0.1235"/>
      <geometry>
        <cylinder length="0.14" radius="0.082"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0.000000 0.000000 0.000000"/>
      <mass value="35.336455"/>
      <inertia ixx="1.849155" ixy="-0.000354" ixz="-0.154188" iyy="1.662671" iyz="0.003292" izz="0.802239"/>
    </inertial>
  </link>
  <link name="left_torso_itb">
    <inertial>
      <origin rpy="0 0 0" xyz="0.000000 0.000000 0.000000"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="right_torso_itb">
    <inertial>
      <origin rpy="0 0 0" xyz="0.000000 0.000000 0.000000"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="head">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 .00953"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/head/H0.DAE"/>
      </geometry>
      <material name="darkgray">
        <color rgba=".2 .2 .2 1"/>
      </material>
    </visual>
    <!-- Upstream: a 1 mm sphere. Replaced by a cylinder about the pan axis containing the visual mesh
         H0.DAE at its visual origin (radial extent 0.0788, z -0.0655..0.0383). The fixed spheres of
         collision_head_link_1/2 (upstream, radius 0.22) still cover the head at every pan angle. -->
    <collision>
      <origin rpy="0 0 0" xyz="0 0 -0.0136"/>
      <geometry>
        <cylinder length="0.104" radius="0.079"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.547767"/>
      <inertia ixx="0.004641" ixy="0.000159" ixz="0.000242" iyy="0.003295" iyz="-0.001324" izz="0.003415"/>
    </inertial>
  </link>
  <link name="sonar_ring">
    <visual>
      <origin rpy="0 0 0" xyz="-.0347 0 .00953"/>
      <geometry>
        <cylinder length="0.01" radius="0.085"/>
      </geometry>
      <material name="darkgray">
        <color rgba=".2 .2 .2 1"/>
      </material>
    </visual>
    <!-- Upstream: a 1 mm sphere. Replaced by the link's own visual cylinder. -->
    <collision>
      <origin rpy="0 0 0" xyz="-.0347 0 .00953"/>
      <geometry>
        <cylinder length="0.01" radius="0.085"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="screen">
    <visual>
      <origin rpy="0 -1.57079632679 0" xyz="0 -.00953 -.0347"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/head/H1.DAE"/>
      </geometry>
      <material name="darkred">
        <color rgba=".5 .1 .1 1"/>
      </material>
    </visual>
    <!-- Upstream: a 1 mm sphere. Replaced by the bounding box of the visual mesh H1.DAE (the face
         screen) at its visual origin: x -0.1338..0.1338, y -0.1089..0.0798, z -0.0590..0.0206. -->
    <collision>
      <origin rpy="0 0 0" xyz="0 -0.0146 -0.0192"/>
      <geometry>
        <box size="0.2676 0.1887 0.0796"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.440171"/>
      <inertia ixx="0.004006" ixy="0.000230" ixz="0.000002" iyy="0.002800" iyz="0.000029" izz="0.001509"/>
    </inertial>
  </link>
  <link name="display">
    <visual>
      <origin rpy="0.2617993877991494 0 0" xyz="0 0 0"/>
      <geometry>
        <box size="0.218 0.16 0.001"/>
      </geometry>
      <material name="black">
        <color rgba="0 0 0 1"/>
      </material>
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="head_camera">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="dummyhead1">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="collision_head_link_1">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <sphere radius="0.001"/>
      </geometry>
      <material name="red">
        <color rgba="0.8 0.3 0.3 0.3"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0.0" xyz="-0.07 -0.04 0.0"/>
      <geometry>
        <sphere radius="0.22"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="collision_head_link_2">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <sphere radius="0.001"/>
      </geometry>
      <material name="red">
        <color rgba="0.8 0.3 0.3 0.3"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="-0.07 0.04 0.00"/>
      <geometry>
        <sphere radius="0.22"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <joint name="collision_head_1" type="fixed">
    <origin rpy="0 0 0" xyz="0.11 0 0.75"/>
    <parent link="base"/>
    <child link="collision_head_link_1"/>
  </joint>
  <joint name="collision_head_2" type="fixed">
    <origin rpy="0 0 0" xyz="0.11 0 0.75"/>
    <parent link="base"/>
    <child link="collision_head_link_2"/>
  </joint>
  <joint name="dummy" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <parent link="head"/>
    <child link="dummyhead1"/>
  </joint>
  <joint name="torso_t0" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <parent link="base"/>
    <child link="torso"/>
    <limit effort="50000" lower="-3.01" upper="3.01" velocity="10000"/>
  </joint>
  <joint name="left_torso_itb_fixed" type="fixed">
    <origin rpy="-1.57079632679 3.1415 0" xyz="-0.08897 0.15593 0.389125"/>
    <parent link="torso"/>
    <child link="left_torso_itb"/>
  </joint>
  <joint name="right_torso_itb_fixed" type="fixed">
    <origin rpy="1.57079632679 0 0" xyz="-0.08897 -0.15593 0.389125"/>
    <parent link="torso"/>
    <child link="right_torso_itb"/>
  </joint>
  <joint name="head_pan" type="revolute">
    <origin rpy="0 0 0" xyz="0.06 0 0.686"/>
    <axis xyz="0 0 1"/>
    <parent link="torso"/>
    <child link="head"/>
    <limit effort="50000" lower="-1.3963" upper="1.3963" velocity="10000"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="head_nod" type="fixed">
    <origin rpy="1.75057 0 1.57079632679" xyz=".1227 0 0"/>
    <parent link="head"/>
    <child link="screen"/>
  </joint>
  <joint name="head_camera" type="fixed">
    <origin rpy="1.75057 0 1.57079632679" xyz="0.12839 0 0.06368"/>
    <parent link="head"/>
    <child link="head_camera"/>
  </joint>
  <joint name="display_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 -0.016 0.0"/>
    <parent link="screen"/>
    <child link="display"/>
  </joint>
  <joint name="sonar_s0" type="fixed">
    <origin rpy="0 0 0" xyz="0.0947 0 .817"/>
    <axis xyz="0 0 1"/>
    <parent link="torso"/>
    <child link="sonar_ring"/>
  </joint>
  <link name="right_arm_mount">
    <!-- all defaults -->
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="right_upper_shoulder">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/upper_shoulder/S0.DAE"/>
      </geometry>
      <material name="darkred">
        <color rgba=".5 .1 .1 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.1361"/>
      <geometry>
        <cylinder length="0.2722" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0.01783 0.00086 0.19127"/>
      <mass value="5.70044"/>
      <inertia ixx="0.04709102262" ixy="0.00012787556" ixz="0.00614870039" iyy="0.03766976455" iyz="0.00078086899" izz="0.03595988478"/>
    </inertial>
  </link>
  <link name="right_lower_shoulder">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/lower_shoulder/S1.DAE"/>
      </geometry>
      <material name="darkred">
        <color rgba=".5 .1 .1 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <cylinder length="0.12" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0.06845 0.00269 -0.00529"/>
      <mass value="3.22698"/>
      <inertia ixx="0.01175209419" ixy="-0.00030096398" ixz="0.00207675762" iyy="0.0278859752" iyz="-0.00018821993" izz="0.02078749298"/>
    </inertial>
  </link>
  <link name="right_upper_elbow">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/upper_elbow/E0.DAE"/>
      </geometry>
      <material name="darkred">
        <color rgba=".5 .1 .1 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 -0.0535"/>
      <geometry>
        <cylinder length="0.107" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00276 0.00132 0.18086"/>
      <mass value="4.31272"/>
      <inertia ixx="0.02661733557" ixy="0.00029270634" ixz="0.00392189887" iyy="0.02844355207" iyz="0.0010838933" izz="0.01248008322"/>
    </inertial>
  </link>
  <link name="right_upper_elbow_visual">
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.1365"/>
      <geometry>
        <cylinder length="0.273" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="right_lower_elbow">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/lower_elbow/E1.DAE"/>
      </geometry>
      <material name="darkred">
        <color rgba=".5 .1 .1 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0.0 0.0 0.0"/>
      <geometry>
        <cylinder length="0.10" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0.02611 0.00159 -0.01117"/>
      <mass value="2.07206"/>
      <inertia ixx="0.00711582686" ixy="0.00036036173" ixz="0.0007459496" iyy="0.01318227876" iyz="-0.00019663418" izz="0.00926852064"/>
    </inertial>
  </link>
  <link name="right_upper_forearm">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/upper_forearm/W0.DAE"/>
      </geometry>
      <material name="darkred">
        <color rgba=".5 .1 .1 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 -0.044"/>
      <geometry>
        <cylinder length="0.088" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00168 0.0046 0.13952"/>
      <mass value="2.24665"/>
      <inertia ixx="0.01667742825" ixy="0.00018403705" ixz="0.00018657629" iyy="0.01675457264" iyz="-0.00064732352" izz="0.0037463115"/>
    </inertial>
  </link>
  <link name="right_upper_forearm_visual">
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.136"/>
      <geometry>
        <cylinder length="0.272" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="right_arm_itb">
    <inertial>
      <origin rpy="0 0 0" xyz="0.000000 0.000000 0.000000"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="right_lower_forearm">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/lower_forearm/W1.DAE"/>
      </geometry>
      <material name="darkred">
        <color rgba=".5 .1 .1 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <cylinder length="0.10" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0.06041 0.00697 0.006"/>
      <mass value="1.60979"/>
      <inertia ixx="0.00387607152" ixy="-0.00044384784" ixz="-0.00021115038" iyy="0.00700537914" iyz="0.00015348067" izz="0.0055275524"/>
    </inertial>
  </link>
  <link name="right_wrist">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/wrist/W2.DAE"/>
      </geometry>
      <material name="lightgrey">
        <color rgba=".1 .1 .1 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <cylinder length="0.165" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0.00198 0.00125 0.01855"/>
      <mass value="0.35093"/>
      <inertia ixx="0.00025289155" ixy="0.00000575311" ixz="-0.00000159345" iyy="0.0002688601" iyz="-0.00000519818" izz="0.0003074118"/>
    </inertial>
  </link>
  <link name="right_hand">
    <collision>
      <origin rpy="0 0 0" xyz="0 0 -0.0232"/>
      <geometry>
        <cylinder length="0.0464" radius="0.04"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0.01093 0.00042 -0.01532"/>
      <mass value="0.19125"/>
      <inertia ixx="0.00017588" ixy="0.00000147073" ixz="0.0000243633" iyy="0.00021166377" iyz="0.00000172689" izz="0.00023745397"/>
    </inertial>
  </link>
  <link name="right_hand_camera">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <cylinder length="0.01" radius="0.02"/>
      </geometry>
      <material name="blue">
        <color rgba="0 0 1 0.8"/>
      </material>
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="right_hand_camera_axis">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="right_hand_range">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <box size="0.005 .02 .005"/>
      </geometry>
      <material name="blue">
        <color rgba="0 0 1 0.8"/>
      </material>
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="right_hand_accelerometer">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <box size="0.01 0.01 0.01"/>
      </geometry>
      <material name="black">
        <color rgba="0 0 0 1"/>
      </material>
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0.000000 0.000000 0.000000"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <joint name="right_torso_arm_mount" type="fixed">
    <origin rpy="0 0 -0.7854" xyz="0.024645 -0.219645 0.118588"/>
    <parent link="torso"/>
    <child link="right_arm_mount"/>
  </joint>
  <joint name="right_s0" type="revolute">
    <origin rpy="0 0 0" xyz="0.055695 0 0.011038"/>
    <axis xyz="0 0 1"/>
    <parent link="right_arm_mount"/>
    <child link="right_upper_shoulder"/>
    <limit effort="50.0" lower="-1.70167993878" upper="1.70167993878" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="right_s1" type="revolute">
    <origin rpy="-1.57079632679 0 0" xyz="0.069 0 0.27035"/>
    <axis xyz="0 0 1"/>
    <parent link="right_upper_shoulder"/>
    <child link="right_lower_shoulder"/>
    <limit effort="50.0" lower="-2.147" upper="1.047" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="right_e0" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.102 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="right_lower_shoulder"/>
    <child link="right_upper_elbow"/>
    <limit effort="50.0" lower="-3.05417993878" upper="3.05417993878" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="right_e0_fixed" type="fixed">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.107 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="right_lower_shoulder"/>
    <child link="right_upper_elbow_visual"/>
  </joint>
  <joint name="right_e1" type="revolute">
    <origin rpy="-1.57079632679 -1.57079632679 0" xyz="0.069 0 0.26242"/>
    <axis xyz="0 0 1"/>
    <parent link="right_upper_elbow"/>
    <child link="right_lower_elbow"/>
    <limit effort="50.0" lower="-0.05" upper="2.618" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="right_w0" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.10359 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="right_lower_elbow"/>
    <child link="right_upper_forearm"/>
    <limit effort="15.0" lower="-3.059" upper="3.059" velocity="4.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="right_w0_fixed" type="fixed">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.088 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="right_lower_elbow"/>
    <child link="right_upper_forearm_visual"/>
  </joint>
  <joint name="right_w0_to_itb_fixed" type="fixed">
    <origin rpy="-1.57079632679 0 1.57079632679" xyz="-0.0565 0 0.12"/>
    <axis xyz="0 0 1"/>
    <parent link="right_upper_forearm"/>
    <child link="right_arm_itb"/>
  </joint>
  <joint name="right_w1" type="revolute">
    <origin rpy="-1.57079632679 -1.57079632679 0" xyz="0.01 0 0.2707"/>
    <axis xyz="0 0 1"/>
    <parent link="right_upper_forearm"/>
    <child link="right_lower_forearm"/>
    <limit effort="15.0" lower="-1.57079632679" upper="2.094" velocity="4.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="right_w2" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.115975 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="right_lower_forearm"/>
    <child link="right_wrist"/>
    <limit effort="15.0" lower="-3.059" upper="3.059" velocity="4.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="right_hand" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.11355"/>
    <axis xyz="0 0 1"/>
    <parent link="right_wrist"/>
    <child link="right_hand"/>
  </joint>
  <joint name="right_hand_camera" type="fixed">
    <origin rpy="0 0 -1.57079633" xyz="0.03825 0.012 0.015355"/>
    <parent link="right_hand"/>
    <child link="right_hand_camera"/>
  </joint>
  <joint name="right_hand_camera_axis" type="fixed">
    <origin rpy="0 0 0" xyz="0.03825 0.012 0.015355"/>
    <parent link="right_hand"/>
    <child link="right_hand_camera_axis"/>
  </joint>
  <joint name="right_hand_range" type="fixed">
    <origin rpy="0 -1.57079632679 -1.57079632679" xyz="0.032 -0.020245 0.0288"/>
    <parent link="right_hand"/>
    <child link="right_hand_range"/>
  </joint>
  <joint name="right_hand_accelerometer" type="fixed">
    <origin rpy="0 0 0" xyz="0.00198 0.000133 -0.0146"/>
    <parent link="right_hand"/>
    <child link="right_hand_accelerometer"/>
  </joint>
  <link name="left_arm_mount">
    <!-- all defaults -->
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="left_upper_shoulder">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/upper_shoulder/S0.DAE"/>
      </geometry>
      <material name="darkred">
        <color rgba=".5 .1 .1 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.1361"/>
      <geometry>
        <cylinder length="0.2722" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0.01783 0.00086 0.19127"/>
      <mass value="5.70044"/>
      <inertia ixx="0.04709102262" ixy="0.00012787556" ixz="0.00614870039" iyy="0.03766976455" iyz="0.00078086899" izz="0.03595988478"/>
    </inertial>
  </link>
  <link name="left_lower_shoulder">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/lower_shoulder/S1.DAE"/>
      </geometry>
      <material name="darkred">
        <color rgba=".5 .1 .1 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <cylinder length="0.12" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0.06845 0.00269 -0.00529"/>
      <mass value="3.22698"/>
      <inertia ixx="0.01175209419" ixy="-0.00030096398" ixz="0.00207675762" iyy="0.0278859752" iyz="-0.00018821993" izz="0.02078749298"/>
    </inertial>
  </link>
  <link name="left_upper_elbow">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/upper_elbow/E0.DAE"/>
      </geometry>
      <material name="darkred">
        <color rgba=".5 .1 .1 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 -0.0535"/>
      <geometry>
        <cylinder length="0.107" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00276 0.00132 0.18086"/>
      <mass value="4.31272"/>
      <inertia ixx="0.02661733557" ixy="0.00029270634" ixz="0.00392189887" iyy="0.02844355207" iyz="0.0010838933" izz="0.01248008322"/>
    </inertial>
  </link>
  <link name="left_upper_elbow_visual">
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.1365"/>
      <geometry>
        <cylinder length="0.273" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="left_lower_elbow">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/lower_elbow/E1.DAE"/>
      </geometry>
      <material name="darkred">
        <color rgba=".5 .1 .1 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0.0 0.0 0.0"/>
      <geometry>
        <cylinder length="0.10" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0.02611 0.00159 -0.01117"/>
      <mass value="2.07206"/>
      <inertia ixx="0.00711582686" ixy="0.00036036173" ixz="0.0007459496" iyy="0.01318227876" iyz="-0.00019663418" izz="0.00926852064"/>
    </inertial>
  </link>
  <link name="left_upper_forearm">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/upper_forearm/W0.DAE"/>
      </geometry>
      <material name="darkred">
        <color rgba=".5 .1 .1 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 -0.044"/>
      <geometry>
        <cylinder length="0.088" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00168 0.0046 0.13952"/>
      <mass value="2.24665"/>
      <inertia ixx="0.01667742825" ixy="0.00018403705" ixz="0.00018657629" iyy="0.01675457264" iyz="-0.00064732352" izz="0.0037463115"/>
    </inertial>
  </link>
  <link name="left_upper_forearm_visual">
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.136"/>
      <geometry>
        <cylinder length="0.272" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="left_arm_itb">
    <inertial>
      <origin rpy="0 0 0" xyz="0.000000 0.000000 0.000000"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="left_lower_forearm">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/lower_forearm/W1.DAE"/>
      </geometry>
      <material name="darkred">
        <color rgba=".5 .1 .1 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <cylinder length="0.10" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0.06041 0.00697 0.006"/>
      <mass value="1.60979"/>
      <inertia ixx="0.00387607152" ixy="-0.00044384784" ixz="-0.00021115038" iyy="0.00700537914" iyz="0.00015348067" izz="0.0055275524"/>
    </inertial>
  </link>
  <link name="left_wrist">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/wrist/W2.DAE"/>
      </geometry>
      <material name="lightgrey">
        <color rgba=".1 .1 .1 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <cylinder length="0.165" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0.00198 0.00125 0.01855"/>
      <mass value="0.35093"/>
      <inertia ixx="0.00025289155" ixy="0.00000575311" ixz="-0.00000159345" iyy="0.0002688601" iyz="-0.00000519818" izz="0.0003074118"/>
    </inertial>
  </link>
  <link name="left_hand">
    <collision>
      <origin rpy="0 0 0" xyz="0 0 -0.0232"/>
      <geometry>
        <cylinder length="0.0464" radius="0.04"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0.01093 0.00042 -0.01532"/>
      <mass value="0.19125"/>
      <inertia ixx="0.00017588" ixy="0.00000147073" ixz="0.0000243633" iyy="0.00021166377" iyz="0.00000172689" izz="0.00023745397"/>
    </inertial>
  </link>
  <link name="left_hand_camera">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <cylinder length="0.01" radius="0.02"/>
      </geometry>
      <material name="blue">
        <color rgba="0 0 1 0.8"/>
      </material>
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="left_hand_camera_axis">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="left_hand_range">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <box size="0.005 .02 .005"/>
      </geometry>
      <material name="blue">
        <color rgba="0 0 1 0.8"/>
      </material>
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="left_hand_accelerometer">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <box size="0.01 0.01 0.01"/>
      </geometry>
      <material name="black">
        <color rgba="0 0 0 1"/>
      </material>
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0.000000 0.000000 0.000000"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <joint name="left_torso_arm_mount" type="fixed">
    <origin rpy="0 0 0.7854" xyz="0.024645 0.219645 0.118588"/>
    <parent link="torso"/>
    <child link="left_arm_mount"/>
  </joint>
  <joint name="left_s0" type="revolute">
    <origin rpy="0 0 0" xyz="0.055695 0 0.011038"/>
    <axis xyz="0 0 1"/>
    <parent link="left_arm_mount"/>
    <child link="left_upper_shoulder"/>
    <limit effort="50.0" lower="-1.70167993878" upper="1.70167993878" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="left_s1" type="revolute">
    <origin rpy="-1.57079632679 0 0" xyz="0.069 0 0.27035"/>
    <axis xyz="0 0 1"/>
    <parent link="left_upper_shoulder"/>
    <child link="left_lower_shoulder"/>
    <limit effort="50.0" lower="-2.147" upper="1.047" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="left_e0" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.102 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="left_lower_shoulder"/>
    <child link="left_upper_elbow"/>
    <limit effort="50.0" lower="-3.05417993878" upper="3.05417993878" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="left_e0_fixed" type="fixed">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.107 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="left_lower_shoulder"/>
    <child link="left_upper_elbow_visual"/>
  </joint>
  <joint name="left_e1" type="revolute">
    <origin rpy="-1.57079632679 -1.57079632679 0" xyz="0.069 0 0.26242"/>
    <axis xyz="0 0 1"/>
    <parent link="left_upper_elbow"/>
    <child link="left_lower_elbow"/>
    <limit effort="50.0" lower="-0.05" upper="2.618" velocity="1.5"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="left_w0" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.10359 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="left_lower_elbow"/>
    <child link="left_upper_forearm"/>
    <limit effort="15.0" lower="-3.059" upper="3.059" velocity="4.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="left_w0_fixed" type="fixed">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.088 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="left_lower_elbow"/>
    <child link="left_upper_forearm_visual"/>
  </joint>
  <joint name="left_w0_to_itb_fixed" type="fixed">
    <origin rpy="-1.57079632679 0 1.57079632679" xyz="-0.0565 0 0.12"/>
    <axis xyz="0 0 1"/>
    <parent link="left_upper_forearm"/>
    <child link="left_arm_itb"/>
  </joint>
  <joint name="left_w1" type="revolute">
    <origin rpy="-1.57079632679 -1.57079632679 0" xyz="0.01 0 0.2707"/>
    <axis xyz="0 0 1"/>
    <parent link="left_upper_forearm"/>
    <child link="left_lower_forearm"/>
    <limit effort="15.0" lower="-1.57079632679" upper="2.094" velocity="4.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="left_w2" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.115975 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="left_lower_forearm"/>
    <child link="left_wrist"/>
    <limit effort="15.0" lower="-3.059" upper="3.059" velocity="4.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="left_hand" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.11355"/>
    <axis xyz="0 0 1"/>
    <parent link="left_wrist"/>
    <child link="left_hand"/>
  </joint>
  <joint name="left_hand_camera" type="fixed">
    <origin rpy="0 0 -1.57079633" xyz="0.03825 0.012 0.015355"/>
    <parent link="left_hand"/>
    <child link="left_hand_camera"/>
  </joint>
  <joint name="left_hand_camera_axis" type="fixed">
    <origin rpy="0 0 0" xyz="0.03825 0.012 0.015355"/>
    <parent link="left_hand"/>
    <child link="left_hand_camera_axis"/>
  </joint>
  <joint name="left_hand_range" type="fixed">
    <origin rpy="0 -1.57079632679 -1.57079632679" xyz="0.032 -0.020245 0.0288"/>
    <parent link="left_hand"/>
    <child link="left_hand_range"/>
  </joint>
  <joint name="left_hand_accelerometer" type="fixed">
    <origin rpy="0 0 0" xyz="0.00198 0.000133 -0.0146"/>
    <parent link="left_hand"/>
    <child link="left_hand_accelerometer"/>
  </joint>
  <link name="pedestal">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://baxter_description/meshes/base/PEDESTAL.DAE"/>
      </geometry>
      <material name="darkgray">
        <color rgba=".2 .2 .2 1"/>
      </material>
    </visual>
    <!-- Replaces meshes/base/pedestal_link_collision.DAE (x -0.502..0.417, |y| <= 0.416,
         z -0.924..-0.062) by a column and a slab that contain it: the column is a 16-sided prism of
         circumradius 0.1622 from z -0.645 to -0.0615 (cylinder radius 0.1625); the four legs and their
         feet are covered by one slab over the whole footprint, z -0.924..-0.645 (it also fills the space
         between the legs near the floor, which the arms never reach). -->
    <collision name="pedestal_column">
      <origin rpy="0 0 0" xyz="0 0 -0.35325"/>
      <geometry>
        <cylinder length="0.5835" radius="0.1625"/>
      </geometry>
    </collision>
    <collision name="pedestal_legs">
      <origin rpy="0 0 0" xyz="-0.04245 0 -0.7846"/>
      <geometry>
        <box size="0.9191 0.8314 0.2792"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="60.86397744"/>
      <inertia ixx="5.0635929" ixy="0.00103417" ixz="0.80199628" iyy="6.08689388" iyz="0.00105311" izz="4.96191932"/>
    </inertial>
  </link>
  <joint name="pedestal_fixed" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.0 0.0"/>
    <parent link="torso"/>
    <child link="pedestal"/>
  </joint>
  <!-- Base of end effector -->
  <link name="left_gripper_base">
    <visual>
      <origin rpy="-1.5707963267948966 3.141592653589793 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://rethink_ee_description/meshes/electric_gripper/electric_gripper_base.DAE"/>
      </geometry>
    </visual>
    <!-- Upstream: a cylinder (radius 0.029, length 0.1, along y) that misses up to 16 mm of the
         gripper body. Replaced by the bounding box of the visual mesh electric_gripper_base.DAE at its
         visual origin: x -0.0386..0.0273, y -0.0528..0.0528, z -0.0275..0.0259 (rounded outwards). -->
    <collision>
      <origin rpy="0 0 0" xyz="-0.0055 0 -0.001"/>
      <geometry>
        <box size="0.067 0.106 0.054"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="-1.5707963267948966 3.141592653589793 0" xyz="0.0 0.0 0.0"/>
      <mass value="0.3"/>
      <inertia ixx="2e-08" ixy="0" ixz="0" iyy="3e-08" iyz="0" izz="2e-08"/>
    </inertial>
  </link>
  <link name="l_gripper_l_finger">
    <visual>
      <origin rpy="0 0 -3.141592653589793" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://rethink_ee_description/meshes/electric_gripper/fingers/extended_narrow.DAE"/>
      </geometry>
    </visual>
    <collision>
      <origin rpy="0 0 -3.141592653589793" xyz="0 0.01725 0.0615"/>
      <geometry>
        <box size="0.01 0.0135 0.1127"/>
      </geometry>
    </collision>
    <!-- Finger bar: the upstream box (it contains the bar of extended_narrow.DAE). Knuckle: upstream
         0.01 x 0.05 x 0.017 missed up to 4.9 mm where the bar joins it; extended to contain the mesh:
         |x| 0..0.0105, |y| <= 0.0253 about the upstream centre, z -0.0003..0.0303. -->
    <collision>
      <origin rpy="0 0 0" xyz="-0.00525 -0.003 0.015"/>
      <geometry>
        <box size="0.0105 0.0506 0.0306"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 -3.141592653589793" xyz="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <gazebo reference="l_gripper_l_finger">
    <mu1>1000</mu1>
    <mu2>1000</mu2>
    <fdir1>0.0 0.0 1.0</fdir1>
    <kp>1e5</kp>
    <kd>1.0</kd>
  </gazebo>
  <link name="l_gripper_l_finger_tip">
    <visual>
      <origin rpy="0 0 3.141592653589793" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://rethink_ee_description/meshes/electric_gripper/fingers/paddle_tip.DAE"/>
      </geometry>
    </visual>
    <!-- Upstream box 0.042 x 0.0065 x 0.037 stopped 2.1 mm short of the pad face. Replaced by the
         bounding box of paddle_tip.DAE (x -0.0203..0.0203, pad face at |y| = 0.0009, z -0.0329..0.0031),
         rounded outwards. -->
    <collision>
      <origin rpy="0 0 0" xyz="0 -0.00375 -0.01475"/>
      <geometry>
        <box size="0.041 0.0095 0.0365"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 3.141592653589793" xyz="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="l_gripper_l_finger_tip_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.01725 0.1127"/>
    <parent link="l_gripper_l_finger"/>
    <child link="l_gripper_l_finger_tip"/>
  </joint>
  <link name="l_gripper_r_finger">
    <visual>
      <origin rpy="0 0 -0.0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://rethink_ee_description/meshes/electric_gripper/fingers/extended_narrow.DAE"/>
      </geometry>
    </visual>
    <collision>
      <origin rpy="0 0 -0.0" xyz="0 -0.01725 0.0615"/>
      <geometry>
        <box size="0.01 0.0135 0.1127"/>
      </geometry>
    </collision>
    <!-- Finger bar: the upstream box (it contains the bar of extended_narrow.DAE). Knuckle: upstream
         0.01 x 0.05 x 0.017 missed up to 4.9 mm where the bar joins it; extended to contain the mesh:
         |x| 0..0.0105, |y| <= 0.0253 about the upstream centre, z -0.0003..0.0303. -->
    <collision>
      <origin rpy="0 0 0" xyz="0.00525 0.003 0.015"/>
      <geometry>
        <box size="0.0105 0.0506 0.0306"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 -0.0" xyz="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <gazebo reference="l_gripper_r_finger">
    <mu1>1000</mu1>
    <mu2>1000</mu2>
    <fdir1>0.0 0.0 1.0</fdir1>
    <kp>1e5</kp>
    <kd>1.0</kd>
  </gazebo>
  <link name="l_gripper_r_finger_tip">
    <visual>
      <origin rpy="0 0 0.0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://rethink_ee_description/meshes/electric_gripper/fingers/paddle_tip.DAE"/>
      </geometry>
    </visual>
    <!-- Upstream box 0.042 x 0.0065 x 0.037 stopped 2.1 mm short of the pad face. Replaced by the
         bounding box of paddle_tip.DAE (x -0.0203..0.0203, pad face at |y| = 0.0009, z -0.0329..0.0031),
         rounded outwards. -->
    <collision>
      <origin rpy="0 0 0" xyz="0 0.00375 -0.01475"/>
      <geometry>
        <box size="0.041 0.0095 0.0365"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0.0" xyz="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="l_gripper_r_finger_tip_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 -0.01725 0.1127"/>
    <parent link="l_gripper_r_finger"/>
    <child link="l_gripper_r_finger_tip"/>
  </joint>
  <!-- Electric Gripper Base Joint -->
  <joint name="left_gripper_base" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.025"/>
    <parent link="left_hand"/>
    <child link="left_gripper_base"/>
  </joint>
  <!-- Electric Gripper Tip joint -->
  <joint name="left_endpoint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.13269999999999998"/>
    <parent link="left_gripper_base"/>
    <child link="left_gripper"/>
  </joint>
  <!-- Electric Gripper Tip link -->
  <link name="left_gripper">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <joint name="l_gripper_l_finger_joint" type="prismatic">
    <origin rpy="0 0 0" xyz="0.0 -0.0014999999999999996 0.02"/>
    <axis xyz="0 1 0"/>
    <parent link="left_gripper_base"/>
    <child link="l_gripper_l_finger"/>
    <limit effort="20.0" lower="0.0" upper="0.020833" velocity="5.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="l_gripper_r_finger_joint" type="prismatic">
    <origin rpy="0 0 0" xyz="0.0 0.0014999999999999996 0.02"/>
    <axis xyz="0 1 0"/>
    <parent link="left_gripper_base"/>
    <child link="l_gripper_r_finger"/>
    <limit effort="20.0" lower="-0.020833" upper="0.0" velocity="5.0"/>
    <mimic joint="l_gripper_l_finger_joint" multiplier="-1.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <transmission name="gripper_left1">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="l_gripper_r_finger_joint">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="gripper_l1_motor1">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="gripper_left2">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="l_gripper_l_finger_joint">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="gripper_l1_motor2">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <gazebo reference="l_gripper_r_finger_joint">
    <implicitSpringDamper>1</implicitSpringDamper>
  </gazebo>
  <gazebo reference="l_gripper_l_finger_joint">
    <implicitSpringDamper>1</implicitSpringDamper>
  </gazebo>
  <!-- Base of end effector -->
  <link name="right_gripper_base">
    <visual>
      <origin rpy="-1.5707963267948966 3.141592653589793 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://rethink_ee_description/meshes/electric_gripper/electric_gripper_base.DAE"/>
      </geometry>
    </visual>
    <!-- Upstream: a cylinder (radius 0.029, length 0.1, along y) that misses up to 16 mm of the
         gripper body. Replaced by the bounding box of the visual mesh electric_gripper_base.DAE at its
         visual origin: x -0.0386..0.0273, y -0.0528..0.0528, z -0.0275..0.0259 (rounded outwards). -->
    <collision>
      <origin rpy="0 0 0" xyz="-0.0055 0 -0.001"/>
      <geometry>
        <box size="0.067 0.106 0.054"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="-1.5707963267948966 3.141592653589793 0" xyz="0.0 0.0 0.0"/>
      <mass value="0.3"/>
      <inertia ixx="2e-08" ixy="0" ixz="0" iyy="3e-08" iyz="0" izz="2e-08"/>
    </inertial>
  </link>
  <link name="r_gripper_l_finger">
    <visual>
      <origin rpy="0 0 -3.141592653589793" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://rethink_ee_description/meshes/electric_gripper/fingers/extended_narrow.DAE"/>
      </geometry>
    </visual>
    <collision>
      <origin rpy="0 0 -3.141592653589793" xyz="0 0.01725 0.0615"/>
      <geometry>
        <box size="0.01 0.0135 0.1127"/>
      </geometry>
    </collision>
    <!-- Finger bar: the upstream box (it contains the bar of extended_narrow.DAE). Knuckle: upstream
         0.01 x 0.05 x 0.017 missed up to 4.9 mm where the bar joins it; extended to contain the mesh:
         |x| 0..0.0105, |y| <= 0.0253 about the upstream centre, z -0.0003..0.0303. -->
    <collision>
      <origin rpy="0 0 0" xyz="-0.00525 -0.003 0.015"/>
      <geometry>
        <box size="0.0105 0.0506 0.0306"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 -3.141592653589793" xyz="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <gazebo reference="r_gripper_l_finger">
    <mu1>1000</mu1>
    <mu2>1000</mu2>
    <fdir1>0.0 0.0 1.0</fdir1>
    <kp>1e5</kp>
    <kd>1.0</kd>
  </gazebo>
  <link name="r_gripper_l_finger_tip">
    <visual>
      <origin rpy="0 0 3.141592653589793" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://rethink_ee_description/meshes/electric_gripper/fingers/half_round_tip.DAE"/>
      </geometry>
    </visual>
    <!-- Upstream cylinder (radius 0.008) missed 0.7 mm of half_round_tip.DAE; radius raised to
         0.0085 (misses at most 0.2 mm). -->
    <collision>
      <origin rpy="0 0 3.141592653589793" xyz="0 -0.0045 -0.015"/>
      <geometry>
        <cylinder length="0.037" radius="0.0085"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 3.141592653589793" xyz="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="r_gripper_l_finger_tip_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.01725 0.1127"/>
    <parent link="r_gripper_l_finger"/>
    <child link="r_gripper_l_finger_tip"/>
  </joint>
  <link name="r_gripper_r_finger">
    <visual>
      <origin rpy="0 0 -0.0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://rethink_ee_description/meshes/electric_gripper/fingers/extended_narrow.DAE"/>
      </geometry>
    </visual>
    <collision>
      <origin rpy="0 0 -0.0" xyz="0 -0.01725 0.0615"/>
      <geometry>
        <box size="0.01 0.0135 0.1127"/>
      </geometry>
    </collision>
    <!-- Finger bar: the upstream box (it contains the bar of extended_narrow.DAE). Knuckle: upstream
         0.01 x 0.05 x 0.017 missed up to 4.9 mm where the bar joins it; extended to contain the mesh:
         |x| 0..0.0105, |y| <= 0.0253 about the upstream centre, z -0.0003..0.0303. -->
    <collision>
      <origin rpy="0 0 0" xyz="0.00525 0.003 0.015"/>
      <geometry>
        <box size="0.0105 0.0506 0.0306"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 -0.0" xyz="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <gazebo reference="r_gripper_r_finger">
    <mu1>1000</mu1>
    <mu2>1000</mu2>
    <fdir1>0.0 0.0 1.0</fdir1>
    <kp>1e5</kp>
    <kd>1.0</kd>
  </gazebo>
  <link name="r_gripper_r_finger_tip">
    <visual>
      <origin rpy="0 0 0.0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://rethink_ee_description/meshes/electric_gripper/fingers/half_round_tip.DAE"/>
      </geometry>
    </visual>
    <!-- Upstream cylinder (radius 0.008) missed 0.7 mm of half_round_tip.DAE; radius raised to
         0.0085 (misses at most 0.2 mm). -->
    <collision>
      <origin rpy="0 0 0.0" xyz="0 0.0045 -0.015"/>
      <geometry>
        <cylinder length="0.037" radius="0.0085"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0.0" xyz="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="r_gripper_r_finger_tip_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 -0.01725 0.1127"/>
    <parent link="r_gripper_r_finger"/>
    <child link="r_gripper_r_finger_tip"/>
  </joint>
  <!-- Electric Gripper Base Joint -->
  <joint name="right_gripper_base" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.025"/>
    <parent link="right_hand"/>
    <child link="right_gripper_base"/>
  </joint>
  <!-- Electric Gripper Tip joint -->
  <joint name="right_endpoint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.13269999999999998"/>
    <parent link="right_gripper_base"/>
    <child link="right_gripper"/>
  </joint>
  <!-- Electric Gripper Tip link -->
  <link name="right_gripper">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.0"/>
    </inertial>
  </link>
  <joint name="r_gripper_l_finger_joint" type="prismatic">
    <origin rpy="0 0 0" xyz="0.0 -0.0014999999999999996 0.02"/>
    <axis xyz="0 1 0"/>
    <parent link="right_gripper_base"/>
    <child link="r_gripper_l_finger"/>
    <limit effort="20.0" lower="0.0" upper="0.020833" velocity="5.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="r_gripper_r_finger_joint" type="prismatic">
    <origin rpy="0 0 0" xyz="0.0 0.0014999999999999996 0.02"/>
    <axis xyz="0 1 0"/>
    <parent link="right_gripper_base"/>
    <child link="r_gripper_r_finger"/>
    <limit effort="20.0" lower="-0.020833" upper="0.0" velocity="5.0"/>
    <mimic joint="r_gripper_l_finger_joint" multiplier="-1.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <transmission name="gripper_right1">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_gripper_r_finger_joint">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="gripper_r1_motor1">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="gripper_right2">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_gripper_l_finger_joint">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="gripper_r1_motor2">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <gazebo reference="r_gripper_r_finger_joint">
    <implicitSpringDamper>1</implicitSpringDamper>
  </gazebo>
  <gazebo reference="r_gripper_l_finger_joint">
    <implicitSpringDamper>1</implicitSpringDamper>
  </gazebo>
</robot>
