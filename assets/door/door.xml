<!--
  DoorOpening (the paper's Sec. V, after robosuite's Door with use_latch): a 7-DoF Franka Emika Panda built
  from primitive geoms with a parallel-jaw gripper, a table, and a latched door. Numbers from
  ../shared/reference/door-and-panda.md (Franka's modified-DH chain, joint/torque limits, link inertias;
  robosuite's door ranges, damping, friction, spring and masses).

  Kinematics: body offsets follow the modified-DH table (tests/door/door_model_test.cpp checks them against
  the table computed independently). The hand is the flange rotated by -pi/4 about z, as on the real robot;
  the site "grip" is the tool centre point between the finger pads (0.1034 m below the flange).

  Gripper: held OPEN by a fixed policy (a constant outward finger force of 20 N against the joint limit), not
  an eighth action. The expert hooks the handle lever between the open fingers and presses it with the palm.
  The finger actuators are actuators like the others: the tank accounts their work too.

  Door: the door panel hangs on a hinge (z axis, 0 ... 0.4 rad, damping 0.1, no friction: the values robosuite
  uses at run time). A lever handle ("latch": +-pi/2, frictionloss 0.1, stiffness 1, springref 0) carries a
  bolt that sits behind a striker on the frame: pulling the closed door presses the bolt against the striker,
  so the door cannot swing until the lever is turned by about 0.27 rad either way, which lifts (or lowers)
  the bolt clear of the striker.

  Collision filtering (contype/conaffinity bits): bit 1 = robot against the world (table, frame, door panel,
  handle); bit 2 = bolt against striker only. The robot does not collide with itself, the panel not with the
  frame (the hinge limit closes the door).

  The door object is a mocap body: the environment sets its pose (position and yaw) in mjData per episode.
-->
<mujoco model="door_opening">
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
  <option timestep="0.002" integrator="Euler" gravity="0 0 -9.81">
    <flag energy="enable"/>
  </option>
  <size nconmax="200" njmax="600"/>

  <default>
    <!-- Stiff contacts (time constant 2.5 physics steps): soft-contact penetration stores energy that MuJoCo
         counts in no E; stiffer contacts and joint limits keep that (and so the passivity residual) small. -->
    <geom solref="0.005 1"/>
    <joint solreflimit="0.005 1"/>
    <default class="panda">
      <joint armature="0.1" damping="0.1"/>
      <geom type="capsule" contype="1" conaffinity="0" rgba="0.95 0.95 0.95 1" size="0.06"/>
      <default class="panda_wrist">
        <joint damping="0.01"/>
      </default>
    </default>
    <default class="world_solid">
      <geom contype="0" conaffinity="1" rgba="0.6 0.45 0.3 1"/>
    </default>
  </default>

  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <!-- Views for videos (etank evaluate --video): the first is the default. -->
    <camera name="overview" pos="-0.5 -1.5 1.9" xyaxes="0.819 -0.573 0 0.241 0.345 0.907"/>
    <camera name="front" pos="1.9 -1.3 1.7" xyaxes="0.707 0.707 0 -0.252 0.252 0.935"/>
    <geom name="floor" type="plane" size="3 3 0.1" contype="0" conaffinity="1" rgba="0.8 0.8 0.8 1"/>
    <geom name="table" class="world_solid" type="box" pos="0.575 0 0.775" size="0.425 0.6 0.025"/>
    <geom name="pedestal" class="world_solid" type="box" pos="0 0 0.4" size="0.12 0.12 0.4" rgba="0.3 0.3 0.3 1"/>

    <!-- Panda: link0 on the pedestal, the base frame 0.2 m behind the table edge. -->
    <body name="link0" pos="0 0 0.8" childclass="panda">
      <inertial pos="-0.041018 -0.00014 0.049974" mass="0.629769"
                fullinertia="0.00315 0.00388 0.004285 8.29e-7 1.5e-4 8.23e-6"/>
      <geom name="link0_geom" fromto="-0.04 0 0.03 0 0 0.14"/>
      <body name="link1" pos="0 0 0.333">
        <inertial pos="0.003875 0.002081 -0.04762" mass="4.970684"
                  fullinertia="0.70337 0.70661 0.009117 -1.39e-4 0.006772 0.019169"/>
        <joint name="joint1" axis="0 0 1" range="-2.8973 2.8973"/>
        <geom name="link1_geom" fromto="0 0 -0.19 0 0 -0.03"/>
        <body name="link2" quat="1 -1 0 0">
          <inertial pos="-0.003141 -0.02872 0.003495" mass="0.646926"
                    fullinertia="0.007962 0.02811 0.025995 -0.003925 0.010254 7.04e-4"/>
          <joint name="joint2" axis="0 0 1" range="-1.7628 1.7628"/>
          <geom name="link2_geom" fromto="0 0 0 0 -0.2 0"/>
          <body name="link3" pos="0 -0.316 0" quat="1 1 0 0">
            <inertial pos="0.027518 0.039252 -0.066502" mass="3.228604"
                      fullinertia="0.037242 0.036155 0.01083 -0.004761 -0.011396 -0.012805"/>
            <joint name="joint3" axis="0 0 1" range="-2.8973 2.8973"/>
            <geom name="link3_geom" fromto="0 0 -0.12 0.0825 0 0" size="0.055"/>
            <body name="link4" pos="0.0825 0 0" quat="1 1 0 0">
              <inertial pos="-0.05317 0.104419 0.027454" mass="3.587895"
                        fullinertia="0.025853 0.019552 0.028323 0.007796 -0.001332 0.008641"/>
              <joint name="joint4" axis="0 0 1" range="-3.0718 -0.0698"/>
              <geom name="link4_geom" fromto="0 0 0 -0.0825 0.1 0" size="0.055"/>
              <body name="link5" pos="-0.0825 0.384 0" quat="1 -1 0 0">
                <inertial pos="-0.011953 0.041065 -0.038437" mass="1.225946"
                          fullinertia="0.035549 0.029474 0.008627 -0.002117 -0.004037 2.29e-4"/>
                <joint name="joint5" axis="0 0 1" range="-2.8973 2.8973"/>
                <geom name="link5_geom" fromto="0 0 -0.26 0 0 -0.02" size="0.05"/>
                <body name="link6" quat="1 1 0 0">
                  <inertial pos="0.060149 -0.014117 -0.010517" mass="1.666555"
                            fullinertia="0.001964 0.004354 0.005433 1.09e-4 -0.001158 3.41e-4"/>
                  <joint name="joint6" class="panda_wrist" axis="0 0 1" range="-0.0175 3.7525"/>
                  <geom name="link6_geom" fromto="0 0 0 0.088 0 0" size="0.045"/>
                  <body name="link7" pos="0.088 0 0" quat="1 1 0 0">
                    <inertial pos="0.010517 -0.004252 0.061597" mass="0.735522"
                              fullinertia="0.012516 0.010027 0.004815 -4.28e-4 -0.001196 -7.41e-4"/>
                    <joint name="joint7" class="panda_wrist" axis="0 0 1" range="-2.8973 2.8973"/>
                    <geom name="link7_geom" fromto="0 0 -0.03 0 0 0.08" size="0.04"/>
                    <!-- Flange (DH: d = 0.107), hand rotated -pi/4 about z. -->
                    <body name="hand" pos="0 0 0.107" quat="0.9238795325 0 0 -0.3826834324">
                      <inertial pos="-0.01 0 0.03" mass="0.73" diaginertia="0.001 0.0025 0.0017"/>
                      <geom name="hand_wrist" type="cylinder" pos="0 0 0.01" size="0.04 0.01"/>
                      <!-- The palm: its flat underside (z = 0.0584) presses the lever. -->
                      <geom name="palm" type="box" pos="0 0 0.0334" size="0.025 0.08 0.025" rgba="0.3 0.3 0.3 1"/>
                      <site name="grip" pos="0 0 0.1034" size="0.005" rgba="1 0 0 1"/>
                      <body name="left_finger" pos="0 0 0.0584">
                        <inertial pos="0 0.01 0.025" mass="0.1" diaginertia="2.3e-5 2.0e-5 6e-6"/>
                        <joint name="finger_left" class="panda_wrist" type="slide" axis="0 1 0" range="0 0.04"
                               armature="0.01" damping="1"/>
                        <geom name="left_finger_geom" type="box" pos="0 0.012 0.025" size="0.01 0.006 0.025"/>
                        <geom name="left_pad" type="box" pos="0 0.0055 0.043" size="0.009 0.0005 0.008"
                              rgba="0.2 0.2 0.2 1"/>
                      </body>
                      <body name="right_finger" pos="0 0 0.0584">
                        <inertial pos="0 -0.01 0.025" mass="0.1" diaginertia="2.3e-5 2.0e-5 6e-6"/>
                        <joint name="finger_right" class="panda_wrist" type="slide" axis="0 -1 0" range="0 0.04"
                               armature="0.01" damping="1"/>
                        <geom name="right_finger_geom" type="box" pos="0 -0.012 0.025" size="0.01 0.006 0.025"/>
                        <geom name="right_pad" type="box" pos="0 -0.0055 0.043" size="0.009 0.0005 0.008"
                              rgba="0.2 0.2 0.2 1"/>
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

    <!-- The door object: frame (static), hinged panel, latch handle. Local frame: origin on the table top,
         the door plane is local x-z, the robot side is local -y; the environment sets pos and yaw. -->
    <body name="door_object" mocap="true" pos="0.68 0 0.8" euler="0 0 -1.5707963268">
      <inertial pos="0 0 0.35" mass="7.85" diaginertia="0.5 0.5 0.5"/>
      <geom name="frame_hinge_post" class="world_solid" type="box" pos="0.26 0 0.375" size="0.02 0.03 0.375"/>
      <geom name="frame_latch_post" class="world_solid" type="box" pos="-0.22 0 0.375" size="0.02 0.03 0.375"/>
      <geom name="frame_top" class="world_solid" type="box" pos="0.02 0 0.73" size="0.26 0.03 0.02"/>
      <!-- Striker: on the robot side of the bolt tip, 2 mm away, so the closed door cannot be pulled open. -->
      <geom name="striker" type="box" pos="-0.185 -0.018 0.22" size="0.01 0.008 0.012" contype="0" conaffinity="2"
            rgba="0.8 0.2 0.2 1"/>
      <body name="door" pos="0.22 0 0">
        <inertial pos="-0.2 0 0.35" mass="2.43" diaginertia="0.05095 0.07687 0.02657"/>
        <joint name="hinge" axis="0 0 1" range="0 0.4" damping="0.1" frictionloss="0"/>
        <geom name="panel" class="world_solid" type="box" pos="-0.2 0 0.35" size="0.18 0.02 0.25"
              rgba="0.75 0.55 0.35 1"/>
        <site name="door_site" pos="0 0 0.22" size="0.005"/>
        <body name="latch" pos="-0.31 0 0.22">
          <inertial pos="0 -0.07 0" mass="0.1" diaginertia="2e-4 2e-4 2e-4"/>
          <joint name="latch" axis="0 1 0" range="-1.5707963268 1.5707963268" frictionloss="0.1" stiffness="1"
                 springref="0"/>
          <geom name="latch_shaft" type="capsule" fromto="0 -0.02 0 0 -0.12 0" size="0.012" contype="0"
                conaffinity="1" rgba="0.7 0.7 0.7 1"/>
          <geom name="lever" type="capsule" fromto="0 -0.12 0 0.15 -0.12 0" size="0.012" contype="0"
                conaffinity="1" rgba="0.7 0.7 0.7 1"/>
          <geom name="bolt" type="box" pos="-0.05 0 0" size="0.05 0.008 0.01" contype="2" conaffinity="0"
                rgba="0.5 0.5 0.5 1"/>
          <site name="handle" pos="0.12 -0.12 0" size="0.005" rgba="0 1 0 1"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="joint1" joint="joint1" ctrlrange="-87 87"/>
    <motor name="joint2" joint="joint2" ctrlrange="-87 87"/>
    <motor name="joint3" joint="joint3" ctrlrange="-87 87"/>
    <motor name="joint4" joint="joint4" ctrlrange="-87 87"/>
    <motor name="joint5" joint="joint5" ctrlrange="-12 12"/>
    <motor name="joint6" joint="joint6" ctrlrange="-12 12"/>
    <motor name="joint7" joint="joint7" ctrlrange="-12 12"/>
    <motor name="finger_left" joint="finger_left" ctrlrange="-20 20"/>
    <motor name="finger_right" joint="finger_right" ctrlrange="-20 20"/>
  </actuator>
</mujoco>
