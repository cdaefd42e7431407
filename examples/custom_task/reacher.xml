<!-- examples/custom_task: a two-link planar arm that reaches a fixed target, a task etank was not built with.
     The arm moves in the horizontal plane (hinge axes along z), so gravity does no work on it; each joint is
     driven by a motor (joint transmission, no bias, no activation), the actuator etank accounts and gates. -->
<mujoco model="reacher">
  <option timestep="0.01" integrator="RK4" gravity="0 0 -9.81"/>
  <default>
    <joint type="hinge" axis="0 0 1" damping="0.05" armature="0.01" limited="false"/>
    <geom type="capsule" size="0.02" rgba="0.3 0.6 0.9 1"/>
  </default>
  <worldbody>
    <camera name="top" pos="0 0 1.6" xyaxes="1 0 0 0 1 0"/>
    <light pos="0 0 2"/>
    <geom name="floor" type="plane" size="0.5 0.5 0.01" pos="0 0 -0.05" rgba="0.9 0.9 0.9 1" contype="0" conaffinity="0"/>
    <site name="target" pos="0.12 0.15 0" size="0.02" rgba="0.9 0.2 0.2 1"/>
    <body name="upper" pos="0 0 0">
      <joint name="shoulder"/>
      <geom name="upper" fromto="0 0 0 0.1 0 0" mass="0.5" contype="0" conaffinity="0"/>
      <body name="fore" pos="0.1 0 0">
        <joint name="elbow"/>
        <geom name="fore" fromto="0 0 0 0.1 0 0" mass="0.3" contype="0" conaffinity="0"/>
        <site name="fingertip" pos="0.1 0 0" size="0.015" rgba="0.2 0.8 0.2 1"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="shoulder" joint="shoulder" ctrllimited="true" ctrlrange="-1 1" gear="0.2"/>
    <motor name="elbow" joint="elbow" ctrllimited="true" ctrlrange="-1 1" gear="0.2"/>
  </actuator>
</mujoco>
