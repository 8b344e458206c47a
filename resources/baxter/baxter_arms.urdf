<?xml version="1.0"?>
<!-- Baxter's kinematic chain: joint origins, axes and limits as in Rethink Robotics'
     baxter_description (RSDK 1.x); links carry no meshes or inertia. Lab frame = "base". -->
<robot name="baxter">
  <link name="base"/>
  <link name="torso"/>
  <joint name="torso_t0" type="fixed"><origin xyz="0 0 0" rpy="0 0 0"/><parent link="base"/><child link="torso"/></joint>
  <link name="head"/>
  <joint name="head_pan" type="revolute"><origin xyz="0.06 0 0.686" rpy="0 0 0"/><axis xyz="0 0 1"/><parent link="torso"/><child link="head"/><limit lower="-1.3963" upper="1.3963" velocity="2.0" effort="50"/></joint>
  <link name="screen"/>
  <joint name="head_nod" type="fixed"><origin xyz="0.1227 0 0" rpy="1.75057 0 1.57079632679"/><parent link="head"/><child link="screen"/></joint>
  <link name="head_camera"/>
  <joint name="head_camera" type="fixed"><origin xyz="0.12839 0 0.06368" rpy="1.75057 0 1.57079632679"/><parent link="head"/><child link="head_camera"/></joint>
  <link name="left_arm_mount"/>
  <joint name="left_torso_arm_mount" type="fixed"><origin xyz="0.024645 0.219645 0.118588" rpy="0 0 0.7854"/><parent link="torso"/><child link="left_arm_mount"/></joint>
  <link name="left_upper_shoulder"/>
  <joint name="left_s0" type="revolute"><origin xyz="0.055695 0 0.011038" rpy="0 0 0"/><axis xyz="0 0 1"/><parent link="left_arm_mount"/><child link="left_upper_shoulder"/><limit lower="-1.70167993878" upper="1.70167993878" velocity="1.5" effort="50"/></joint>
  <link name="left_lower_shoulder"/>
  <joint name="left_s1" type="revolute"><origin xyz="0.069 0 0.27035" rpy="-1.57079632679 0 0"/><axis xyz="0 0 1"/><parent link="left_upper_shoulder"/><child link="left_lower_shoulder"/><limit lower="-2.147" upper="1.047" velocity="1.5" effort="50"/></joint>
  <link name="left_upper_elbow"/>
  <joint name="left_e0" type="revolute"><origin xyz="0.102 0 0" rpy="1.57079632679 0 1.57079632679"/><axis xyz="0 0 1"/><parent link="left_lower_shoulder"/><child link="left_upper_elbow"/><limit lower="-3.05417993878" upper="3.05417993878" velocity="1.5" effort="50"/></joint>
  <link name="left_lower_elbow"/>
  <joint name="left_e1" type="revolute"><origin xyz="0.069 0 0.26242" rpy="-1.57079632679 -1.57079632679 0"/><axis xyz="0 0 1"/><parent link="left_upper_elbow"/><child link="left_lower_elbow"/><limit lower="-0.05" upper="2.618" velocity="1.5" effort="50"/></joint>
  <link name="left_upper_forearm"/>
  <joint name="left_w0" type="revolute"><origin xyz="0.10359 0 0" rpy="1.57079632679 0 1.57079632679"/><axis xyz="0 0 1"/><parent link="left_lower_elbow"/><child link="left_upper_forearm"/><limit lower="-3.059" upper="3.059" velocity="4.0" effort="50"/></joint>
  <link name="left_lower_forearm"/>
  <joint name="left_w1" type="revolute"><origin xyz="0.01 0 0.2707" rpy="-1.57079632679 -1.57079632679 0"/><axis xyz="0 0 1"/><parent link="left_upper_forearm"/><child link="left_lower_forearm"/><limit lower="-1.57079632679" upper="2.094" velocity="4.0" effort="50"/></joint>
  <link name="left_wrist"/>
  <joint name="left_w2" type="revolute"><origin xyz="0.115975 0 0" rpy="1.57079632679 0 1.57079632679"/><axis xyz="0 0 1"/><parent link="left_lower_forearm"/><child link="left_wrist"/><limit lower="-3.059" upper="3.059" velocity="4.0" effort="50"/></joint>
  <link name="left_hand"/>
  <joint name="left_hand" type="fixed"><origin xyz="0 0 0.11355" rpy="0 0 0"/><parent link="left_wrist"/><child link="left_hand"/></joint>
  <link name="left_gripper"/>
  <joint name="left_endpoint" type="fixed"><origin xyz="0 0 0.025" rpy="0 0 0"/><parent link="left_hand"/><child link="left_gripper"/></joint>
  <link name="right_arm_mount"/>
  <joint name="right_torso_arm_mount" type="fixed"><origin xyz="0.024645 -0.219645 0.118588" rpy="0 0 -0.7854"/><parent link="torso"/><child link="right_arm_mount"/></joint>
  <link name="right_upper_shoulder"/>
  <joint name="right_s0" type="revolute"><origin xyz="0.055695 0 0.011038" rpy="0 0 0"/><axis xyz="0 0 1"/><parent link="right_arm_mount"/><child link="right_upper_shoulder"/><limit lower="-1.70167993878" upper="1.70167993878" velocity="1.5" effort="50"/></joint>
  <link name="right_lower_shoulder"/>
  <joint name="right_s1" type="revolute"><origin xyz="0.069 0 0.27035" rpy="-1.57079632679 0 0"/><axis xyz="0 0 1"/><parent link="right_upper_shoulder"/><child link="right_lower_shoulder"/><limit lower="-2.147" upper="1.047" velocity="1.5" effort="50"/></joint>
  <link name="right_upper_elbow"/>
  <joint name="right_e0" type="revolute"><origin xyz="0.102 0 0" rpy="1.57079632679 0 1.57079632679"/><axis xyz="0 0 1"/><parent link="right_lower_shoulder"/><child link="right_upper_elbow"/><limit lower="-3.05417993878" upper="3.05417993878" velocity="1.5" effort="50"/></joint>
  <link name="right_lower_elbow"/>
  <joint name="right_e1" type="revolute"><origin xyz="0.069 0 0.26242" rpy="-1.57079632679 -1.57079632679 0"/><axis xyz="0 0 1"/><parent link="right_upper_elbow"/><child link="right_lower_elbow"/><limit lower="-0.05" upper="2.618" velocity="1.5" effort="50"/></joint>
  <link name="right_upper_forearm"/>
  <joint name="right_w0" type="revolute"><origin xyz="0.10359 0 0" rpy="1.57079632679 0 1.57079632679"/><axis xyz="0 0 1"/><parent link="right_lower_elbow"/><child link="right_upper_forearm"/><limit lower="-3.059" upper="3.059" velocity="4.0" effort="50"/></joint>
  <link name="right_lower_forearm"/>
  <joint name="right_w1" type="revolute"><origin xyz="0.01 0 0.2707" rpy="-1.57079632679 -1.57079632679 0"/><axis xyz="0 0 1"/><parent link="right_upper_forearm"/><child link="right_lower_forearm"/><limit lower="-1.57079632679" upper="2.094" velocity="4.0" effort="50"/></joint>
  <link name="right_wrist"/>
  <joint name="right_w2" type="revolute"><origin xyz="0.115975 0 0" rpy="1.57079632679 0 1.57079632679"/><axis xyz="0 0 1"/><parent link="right_lower_forearm"/><child link="right_wrist"/><limit lower="-3.059" upper="3.059" velocity="4.0" effort="50"/></joint>
  <link name="right_hand"/>
  <joint name="right_hand" type="fixed"><origin xyz="0 0 0.11355" rpy="0 0 0"/><parent link="right_wrist"/><child link="right_hand"/></joint>
  <link name="right_gripper"/>
  <joint name="right_endpoint" type="fixed"><origin xyz="0 0 0.025" rpy="0 0 0"/><parent link="right_hand"/><child link="right_gripper"/></joint>
</robot>
