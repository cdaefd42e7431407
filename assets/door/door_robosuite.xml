<!--
  The Door of robosuite v1.0 (Door-Panda with use_latch, the scene robosuite-benchmark's agents were trained
  in), rebuilt for etank in robosuite's own world frame, so that the 46 observation values are the numbers
  those agents saw. Every number below is robosuite v1.0.0's (its compiled Door-Panda scene, panda/robot.xml,
  panda_gripper.xml, door_lock.xml, table arena, Door and Panda classes); what is not robosuite's is said so.

  World frame (robosuite's): the Panda's link0 at (-0.56, 0, 0.913), the table top at z = 0.8 around
  (-0.2, -0.35); the door object's origin 0.3 m above the table top at (-0.2, -0.35) + (x, y), x in
  [0.07, 0.09], y in [-0.01, 0.01], yaw in [-pi/2 - 0.25, -pi/2] (set per episode by the environment: a
  mocap body here, a static body whose model pose robosuite rewrites at reset).

  Panda: robosuite's kinematic chain (Franka's modified DH, the hand at 0.1065 m), its simplified inertias
  (masses 3, 3, 2, 2, 2, 1.5, 0.5 kg, hand 0.5 kg, gripper 0.3 kg, diagonal inertias 0.05-0.3 kg m^2), joint
  damping 0.1 (joints 1-5) and 0.01 (6, 7), no armature, torque limits +-80 N m (joints 1-5) and +-12 N m
  (6, 7). NOT robosuite's: its collision meshes are replaced by capsules and boxes that enclose each mesh's
  vertices (fitted to robosuite's link*.stl, hand.stl and finger.stl; the finger tips are robosuite's boxes),
  and the robot does not collide with itself (robosuite's meshes may). The gripper's position servos (kp 1e6,
  force +-20 N) are motors here, their servo law computed by the environment's controller.

  Door (door_lock.xml, all primitives, so exact): frame posts, panel, lever handle and latch; hinge range 0 ...
  0.4 rad with the damping 0.1 and friction 0 that the Door environment sets; the latch (+-1.57 rad,
  frictionloss 0.1, stiffness 1) carries a bolt ("latch", "latch_tip") behind the frame post that stops the
  closed door until the lever is turned.

  Contacts: MuJoCo's defaults as robosuite uses them (solref 0.02 1; the finger pads' own values), elliptic
  cones with impratio 20. Collision bits: robot geoms contype 1 conaffinity 0 (they touch the world and the
  door, not each other); world and door geoms contype 1 conaffinity 1.
-->
<mujoco model="door_robosuite">
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
  <option timestep="0.002" integrator="Euler" gravity="0 0 -9.81" cone="elliptic" impratio="20">
    <flag energy="enable"/>
  </option>
  <size nconmax="500" njmax="2000"/>

  <default>
    <default class="robot">
      <geom contype="1" conaffinity="0" rgba="0.95 0.95 0.95 1"/>
      <default class="finger">
        <geom type="box" condim="4" solref="0.02 1" friction="1 0.005 0.0001" rgba="0.5 0.5 0.5 1"/>
      </default>
      <default class="finger_tip">
        <geom type="box" solref="0.01 0.5" friction="2 0.05 0.0001" rgba="0.2 0.2 0.2 1"/>
      </default>
    </default>
    <default class="world_solid">
      <geom contype="1" conaffinity="1" rgba="0.6 0.45 0.3 1"/>
    </default>
    <default class="door_metal">
      <geom contype="1" conaffinity="1" rgba="0.9 0.8 0.4 1"/>
    </default>
  </default>

  <worldbody>
    <light pos="1.0 1.0 4.0" dir="0 -0.15 -1"/>
    <light pos="-3.0 -3.0 4.0" dir="0 -0.15 -1"/>
    <!-- Views for videos (etank evaluate --video): the first is the default. robosuite's frontview and
         agentview. -->
    <camera name="frontview" pos="1.6 0.0 1.45" quat="0.56 0.43 0.43 0.56"/>
    <camera name="agentview" pos="0.5 0.0 1.35" quat="0.653 0.271 0.271 0.653"/>
    <geom name="floor" class="world_solid" type="plane" size="3 3 0.125" rgba="0.8 0.8 0.8 1"/>
    <geom name="table" class="world_solid" type="box" pos="-0.2 -0.35 0.775" size="0.4 0.15 0.025"
          friction="1 0.005 0.0001"/>

    <!-- Panda: link0 (fixed, with robosuite's pedestal cylinder) at robosuite's base position. -->
    <body name="link0" pos="-0.56 0 0.913" childclass="robot">
      <inertial pos="0 0 0.05" mass="4" diaginertia="0.4 0.4 0.4"/>
      <geom name="pedestal" type="cylinder" pos="-0.02 0 -0.29" size="0.18 0.31" rgba="0.2 0.2 0.2 1"/>
      <geom name="link0_geom" type="box" pos="-0.041 0 0.07" size="0.113 0.095 0.07"/>
      <body name="link1" pos="0 0 0.333">
        <inertial pos="0 0 -0.07" mass="3" diaginertia="0.3 0.3 0.3"/>
        <joint name="joint1" axis="0 0 1" range="-2.8973 2.8973" damping="0.1"/>
        <geom name="link1_geom" type="capsule" fromto="0 0 -0.137 0 0 0" size="0.055"/>
        <geom name="link1_shoulder" type="capsule" fromto="0 0 0 0 -0.074 0" size="0.055"/>
        <body name="link2" quat="0.707107 -0.707107 0 0">
          <inertial pos="0 -0.1 0" mass="3" diaginertia="0.3 0.3 0.3"/>
          <joint name="joint2" axis="0 0 1" range="-1.7628 1.7628" damping="0.1"/>
          <geom name="link2_geom" type="capsule" fromto="0 0 0 0 -0.139 0" size="0.055"/>
          <geom name="link2_shoulder" type="capsule" fromto="0 0 0 0 0 0.074" size="0.055"/>
          <body name="link3" pos="0 -0.316 0" quat="0.707107 0.707107 0 0">
            <inertial pos="0.04 0 -0.05" mass="2" diaginertia="0.2 0.2 0.2"/>
            <joint name="joint3" axis="0 0 1" range="-2.8973 2.8973" damping="0.1"/>
            <geom name="link3_geom" type="capsule" fromto="0 0 -0.066 0 0 0" size="0.055"/>
            <geom name="link3_elbow" type="capsule" fromto="0.0825 0 0 0.0825 0.056 0" size="0.055"/>
            <body name="link4" pos="0.0825 0 0" quat="0.707107 0.707107 0 0">
              <inertial pos="-0.04 0.05 0" mass="2" diaginertia="0.2 0.2 0.2"/>
              <joint name="joint4" axis="0 0 1" range="-3.0718 -0.0698" damping="0.1"/>
              <geom name="link4_geom" type="capsule" fromto="0 0 0 0 0 0.056" size="0.055"/>
              <geom name="link4_elbow" type="capsule" fromto="-0.0825 0 0 -0.0825 0.069 0" size="0.055"/>
              <body name="link5" pos="-0.0825 0.384 0" quat="0.707107 -0.707107 0 0">
                <inertial pos="0 0 -0.15" mass="2" diaginertia="0.2 0.2 0.2"/>
                <joint name="joint5" axis="0 0 1" range="-2.8973 2.8973" damping="0.1"/>
                <geom name="link5_geom" type="capsule" fromto="0 0 -0.21 0 0 0" size="0.055"/>
                <geom name="link5_forearm" type="capsule" fromto="0 0 0 0 0.075 0" size="0.055"/>
                <body name="link6" quat="0.707107 0.707107 0 0">
                  <inertial pos="0.06 0 0" mass="1.5" diaginertia="0.1 0.1 0.1"/>
                  <joint name="joint6" axis="0 0 1" range="-0.0175 3.7525" damping="0.01"/>
                  <geom name="link6_geom" type="capsule" fromto="0 0 0 0 0 0.011" size="0.045"/>
                  <geom name="link6_wrist" type="capsule" fromto="0.088 0 0 0.088 0.031 0" size="0.051"/>
                  <body name="link7" pos="0.088 0 0" quat="0.707107 0.707107 0 0">
                    <inertial pos="0 0 0.08" mass="0.5" diaginertia="0.05 0.05 0.05"/>
                    <joint name="joint7" axis="0 0 1" range="-2.8973 2.8973" damping="0.01"/>
                    <geom name="link7_geom" type="capsule" fromto="0 0 0.07 0 0 0.09" size="0.044"/>
                    <geom name="link7_flange" type="capsule" fromto="0 0 0.085 0.045 0.045 0.085" size="0.035"/>
                    <!-- robosuite's right_hand: its orientation is the observation's eef quaternion. -->
                    <body name="hand" pos="0 0 0.1065" quat="0.924 0 0 -0.383">
                      <inertial pos="0 0 0" mass="0.5" diaginertia="0.05 0.05 0.05"/>
                      <!-- robosuite's right_gripper (the Panda hand), a quarter turn about z. -->
                      <body name="gripper" quat="0.707107 0 0 -0.707107">
                        <inertial pos="0 0 0.17" quat="0.707107 0.707107 0 0" mass="0.3" diaginertia="0.09 0.07 0.05"/>
                        <geom name="hand_base" type="box" pos="0 0 0.0045" size="0.104 0.032 0.0155"/>
                        <geom name="hand_top" type="box" pos="0 0 0.043" size="0.1 0.021 0.023"/>
                        <!-- The end-effector point of the observation and the reward (robosuite's grip_site). -->
                        <site name="grip_site" pos="0 0 0.097" size="0.005" rgba="1 0 0 1"/>
                        <body name="leftfinger" pos="0 0 0.0524" quat="0.707107 0 0 0.707107">
                          <inertial pos="0 0 0.05" mass="0.1" diaginertia="0.01 0.01 0.005"/>
                          <joint name="finger_joint1" type="slide" axis="0 1 0" range="0 0.04" damping="100"/>
                          <geom name="finger1_geom" class="finger" pos="0 0.0132 0.0269" size="0.0105 0.0132 0.0269"/>
                          <body name="finger_joint1_tip" pos="0 0.0085 0.056">
                            <inertial pos="0 0 0" quat="0 0 0 1" mass="0.01" diaginertia="0.01 0.01 0.01"/>
                            <geom name="finger1_tip" class="finger_tip" pos="0 -0.005 -0.015" size="0.008 0.004 0.008"/>
                          </body>
                        </body>
                        <body name="rightfinger" pos="0 0 0.0524" quat="0.707107 0 0 0.707107">
                          <inertial pos="0 0 0.05" mass="0.1" diaginertia="0.01 0.01 0.005"/>
                          <joint name="finger_joint2" type="slide" axis="0 1 0" range="-0.04 0" damping="100"/>
                          <geom name="finger2_geom" class="finger" pos="0 -0.0132 0.0269" size="0.0105 0.0132 0.0269"/>
                          <body name="finger_joint2_tip" pos="0 -0.0085 0.056">
                            <inertial pos="0 0 0" quat="0 0 0 1" mass="0.01" diaginertia="0.01 0.01 0.01"/>
                            <geom name="finger2_tip" class="finger_tip" pos="0 0.005 -0.015" size="0.008 0.004 0.008"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>

    <!-- robosuite's Door object (door_lock.xml); the environment sets this body's pose per episode. -->
    <body name="Door" mocap="true" pos="-0.12 -0.35 1.1" quat="0.7071068 0 0 -0.7071068">
      <body name="frame" pos="0 0.22 0" quat="0.707388 0 0 -0.706825">
        <inertial pos="0.3 0 0" quat="0.5 0.5 0.5 0.5" mass="7.85398" diaginertia="0.923301 0.764585 0.168533"/>
        <geom name="r_frame" class="world_solid" type="cylinder" pos="0.555 0 0" size="0.03 0.3" rgba="1 1 1 1"/>
        <geom name="l_frame" class="world_solid" type="cylinder" pos="0.045 0 0" size="0.03 0.3" rgba="1 1 1 1"/>
        <body name="door" pos="0.3 0 0">
          <inertial pos="0.0296816 -0.00152345 0" quat="0.701072 0 0 0.713091" mass="2.43455"
                    diaginertia="0.0913751 0.0521615 0.043714"/>
          <joint name="door_hinge" pos="0.255 0 0" axis="0 0 1" range="0 0.4" damping="0.1" frictionloss="0"/>
          <geom name="door_box" class="world_solid" type="box" size="0.22 0.02 0.29" friction="1 1 1"
                rgba="0.45 0.3 0.2 1"/>
          <body name="latch" pos="-0.175 0 -0.025">
            <inertial pos="-0.017762 0.0138544 0" quat="0.365653 0.605347 -0.36522 0.605365" mass="0.1"
                      diaginertia="0.0483771 0.0410001 0.0111013"/>
            <joint name="latch_joint" axis="0 1 0" range="-1.57 1.57" frictionloss="0.1" damping="0" springref="0"
                   stiffness="1"/>
            <geom name="handle_base" class="door_metal" type="cylinder" fromto="0 0.0625 0 0 -0.125 0" size="0.025"/>
            <geom name="handle" class="door_metal" type="box" pos="0.075 -0.10 0" size="0.075 0.015 0.02"/>
            <geom name="latch" class="door_metal" type="box" pos="-0.03125 0.05 0" quat="0.707388 0 0.706825 0"
                  size="0.025 0.0125 0.03125"/>
            <geom name="latch_tip" class="door_metal" type="cylinder" pos="-0.0625 0.05 0"
                  quat="0.707388 0.706825 0 0" size="0.025 0.0125"/>
            <site name="door_handle" pos="0.125 -0.10 0" size="0.005" rgba="0 0 1 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="joint1" joint="joint1" ctrlrange="-80 80"/>
    <motor name="joint2" joint="joint2" ctrlrange="-80 80"/>
    <motor name="joint3" joint="joint3" ctrlrange="-80 80"/>
    <motor name="joint4" joint="joint4" ctrlrange="-80 80"/>
    <motor name="joint5" joint="joint5" ctrlrange="-80 80"/>
    <motor name="joint6" joint="joint6" ctrlrange="-12 12"/>
    <motor name="joint7" joint="joint7" ctrlrange="-12 12"/>
    <!-- robosuite's gripper position servos' force limit; the servo law is the environment's. -->
    <motor name="finger_joint1" joint="finger_joint1" ctrlrange="-20 20"/>
    <motor name="finger_joint2" joint="finger_joint2" ctrlrange="-20 20"/>
  </actuator>
</mujoco>
