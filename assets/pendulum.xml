<!-- The paper's Pendulum (Sec. V): a 0.5 m, 1 kg rod on a torque-controlled pivot with friction loss.
     Numbers from the authors' public code (see shared/reference/pendulum-and-sac.md). q = 0 points along
     +y (horizontal), q = -pi/2 hangs down, q = +pi/2 is upright (sin q = 1, the goal). -->
<mujoco model="pendulum">
  <option timestep="0.01" integrator="RK4" gravity="0 0 -9.81">
    <flag energy="enable"/>
  </option>
  <default>
    <joint armature="1" damping="1"/>
  </default>
  <asset>
    <!-- Looks only (videos): a sky to see the rod against. -->
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.45 0.55 0.7" rgb2="0.08 0.08 0.12" width="64" height="64"/>
  </asset>
  <worldbody>
    <!-- The default view of videos (etank evaluate --video): along the hinge axis, +y to the right, +z up. -->
    <camera name="side" pos="1.3 0 0" xyaxes="0 1 0 0 0 1"/>
    <body name="rod" pos="0 0 0">
      <joint name="hinge" type="hinge" axis="1 0 0" limited="false" frictionloss="0.01"/>
      <geom name="rod" type="capsule" fromto="0 0.5 0 0 0 0" size="0.01" mass="1" rgba="0.95 0.6 0.2 1"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="torque" joint="hinge" ctrllimited="true" ctrlrange="-1 1" gear="5"/>
  </actuator>
</mujoco>
