<!-- Test variant of pendulum.xml without damping and friction loss: the change of MuJoCo's mechanical
     energy must equal the work of the actuator (and of any external wrench) to integrator accuracy. -->
<mujoco model="pendulum_lossless">
  <option timestep="0.01" integrator="RK4" gravity="0 0 -9.81">
    <flag energy="enable"/>
  </option>
  <default>
    <joint armature="1" damping="0"/>
  </default>
  <worldbody>
    <body name="rod" pos="0 0 0">
      <joint name="hinge" type="hinge" axis="1 0 0" limited="false" frictionloss="0"/>
      <geom name="rod" type="capsule" fromto="0 0.5 0 0 0 0" size="0.01" mass="1"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="torque" joint="hinge" ctrllimited="true" ctrlrange="-1 1" gear="5"/>
  </actuator>
</mujoco>
