<!-- A planar cheetah for locomotion under an energy budget (issue 35). Its structure and every number that
     shapes the dynamics follow Gymnasium's HalfCheetah (gymnasium/envs/mujoco/assets/half_cheetah.xml, after
     P. Wawrzynski, "A Cat-Like Robot Real-Time Learning to Run"): the same bodies, capsules, joints, ranges,
     springs, dampers, armature, contact parameters, gears, total mass and timestep, written out here for etank.
     What differs, and why:
       - <flag energy="enable"/>: MuJoCo's potential (gravity + joint springs) and kinetic energy, the E of
         the passivity monitor (MujocoEnv enables it anyway; said here so the model reads as it runs);
       - materials and textures are plain colours (looks only: nothing here collides differently).
     Generalised coordinates, in this order: rootx, rootz (slides, m), rooty (hinge, rad), then the six actuated
     hinges bthigh, bshin, bfoot, fthigh, fshin, ffoot. qpos = 0 is the torso level at 0.7 m, legs as drawn.
     The two legs are the tank's ports (envs/cheetah.cpp: back = the first three motors, front = the last). -->
<mujoco model="cheetah">
  <compiler angle="radian" inertiafromgeom="true" settotalmass="14"/>
  <!-- Euler (MuJoCo's default, as published) at 0.01 s; the task steps 5 of them per action (50 ms). -->
  <option timestep="0.01" gravity="0 0 -9.81">
    <flag energy="enable"/>
  </option>
  <size nstack="300000"/>
  <default>
    <!-- Every hinge is limited, sprung towards 0 and damped; the root joints override all of it below. -->
    <joint limited="true" armature="0.1" damping="0.01" stiffness="8" solreflimit="0.02 1" solimplimit="0 0.8 0.03"/>
    <!-- The body's capsules collide with the floor only (contype 1, conaffinity 0; the floor has conaffinity 1). -->
    <geom contype="1" conaffinity="0" condim="3" friction="0.4 0.1 0.1" solref="0.02 1" solimp="0 0.8 0.01"
          rgba="0.8 0.6 0.4 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1"/>
  </default>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="1 1 1" rgb2="0 0 0" width="100" height="100"/>
    <texture name="ground" type="2d" builtin="checker" rgb1="0 0 0" rgb2="0.8 0.8 0.8" width="100" height="100"/>
    <material name="ground" texture="ground" texrepeat="60 60" reflectance="0.5" shininess="1" specular="1"/>
  </asset>
  <worldbody>
    <light directional="true" pos="0 0 1.3" dir="0 0 -1.3" diffuse="1 1 1" specular="0.1 0.1 0.1"/>
    <geom name="floor" type="plane" size="40 40 40" conaffinity="1" condim="3" material="ground" rgba="0.8 0.9 0.8 1"/>
    <body name="torso" pos="0 0 0.7">
      <!-- The first camera is the one videos use: it follows the centre of mass from the side. -->
      <camera name="track" mode="trackcom" pos="0 -3 0.3" xyaxes="1 0 0 0 0 1"/>
      <joint name="rootx" type="slide" axis="1 0 0" limited="false" armature="0" damping="0" stiffness="0"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false" armature="0" damping="0" stiffness="0"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false" armature="0" damping="0" stiffness="0"/>
      <geom name="torso" type="capsule" fromto="-0.5 0 0 0.5 0 0" size="0.046"/>
      <geom name="head" type="capsule" pos="0.6 0 0.1" axisangle="0 1 0 0.87" size="0.046 0.15"/>
      <body name="bthigh" pos="-0.5 0 0">
        <joint name="bthigh" type="hinge" axis="0 1 0" range="-0.52 1.05" stiffness="240" damping="6"/>
        <geom name="bthigh" type="capsule" pos="0.1 0 -0.13" axisangle="0 1 0 -3.8" size="0.046 0.145"/>
        <body name="bshin" pos="0.16 0 -0.25">
          <joint name="bshin" type="hinge" axis="0 1 0" range="-0.785 0.785" stiffness="180" damping="4.5"/>
          <geom name="bshin" type="capsule" pos="-0.14 0 -0.07" axisangle="0 1 0 -2.03" size="0.046 0.15"
                rgba="0.9 0.6 0.6 1"/>
          <body name="bfoot" pos="-0.28 0 -0.14">
            <joint name="bfoot" type="hinge" axis="0 1 0" range="-0.4 0.785" stiffness="120" damping="3"/>
            <geom name="bfoot" type="capsule" pos="0.03 0 -0.097" axisangle="0 1 0 -0.27" size="0.046 0.094"
                  rgba="0.9 0.6 0.6 1"/>
          </body>
        </body>
      </body>
      <body name="fthigh" pos="0.5 0 0">
        <joint name="fthigh" type="hinge" axis="0 1 0" range="-1 0.7" stiffness="180" damping="4.5"/>
        <geom name="fthigh" type="capsule" pos="-0.07 0 -0.12" axisangle="0 1 0 0.52" size="0.046 0.133"/>
        <body name="fshin" pos="-0.14 0 -0.24">
          <joint name="fshin" type="hinge" axis="0 1 0" range="-1.2 0.87" stiffness="120" damping="3"/>
          <geom name="fshin" type="capsule" pos="0.065 0 -0.09" axisangle="0 1 0 -0.6" size="0.046 0.106"
                rgba="0.9 0.6 0.6 1"/>
          <body name="ffoot" pos="0.13 0 -0.18">
            <joint name="ffoot" type="hinge" axis="0 1 0" range="-0.5 0.5" stiffness="60" damping="1.5"/>
            <geom name="ffoot" type="capsule" pos="0.045 0 -0.07" axisangle="0 1 0 -0.6" size="0.046 0.07"
                  rgba="0.9 0.6 0.6 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <!-- Torque motors, control in [-1, 1] times the gear [N·m]; actuators in joint order (back leg, front leg). -->
  <actuator>
    <motor name="bthigh" joint="bthigh" gear="120"/>
    <motor name="bshin" joint="bshin" gear="90"/>
    <motor name="bfoot" joint="bfoot" gear="60"/>
    <motor name="fthigh" joint="fthigh" gear="120"/>
    <motor name="fshin" joint="fshin" gear="60"/>
    <motor name="ffoot" joint="ffoot" gear="30"/>
  </actuator>
</mujoco>
