<!-- Particle tracking a moving goal. A 0.3 kg point mass on two slides (x, y; damping 1)
     with a motor on each (gear 1, ctrl in [-1, 1]), inside four walls (+-0.3 m) with a
     box obstacle at the centre; contacts on. The goal is the mocap body `goal`, which the
     task moves along (0.25 sin t, 0.25 cos(t / pi)). 10 ms steps; 50 Hz control = 2 steps.
     The particle starts at rest at (0, -0.2), with the obstacle between it and the goal. -->
<mujoco model="particle">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="Euler"/>
  <default>
    <joint type="slide" damping="1" limited="false"/>
    <geom friction="0.2 0.005 0.0001"/>
  </default>
  <worldbody>
    <light pos="0 0 2" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="0.35 0.35 0.01" pos="0 0 -0.02" rgba="0.9 0.9 0.9 1" contype="0" conaffinity="0"/>
    <geom name="wall_px" type="box" pos="0.31 0 0" size="0.01 0.32 0.03" rgba="0.4 0.4 0.4 1"/>
    <geom name="wall_nx" type="box" pos="-0.31 0 0" size="0.01 0.32 0.03" rgba="0.4 0.4 0.4 1"/>
    <geom name="wall_py" type="box" pos="0 0.31 0" size="0.32 0.01 0.03" rgba="0.4 0.4 0.4 1"/>
    <geom name="wall_ny" type="box" pos="0 -0.31 0" size="0.32 0.01 0.03" rgba="0.4 0.4 0.4 1"/>
    <geom name="obstacle" type="box" pos="0 0 0" size="0.03 0.03 0.03" rgba="0.6 0.3 0.3 1"/>
    <body name="goal" mocap="true" pos="0 0.25 0">
      <geom name="goal" type="sphere" size="0.015" rgba="0.2 0.8 0.2 0.6" contype="0" conaffinity="0"/>
    </body>
    <body name="pointmass" pos="0 0 0">
      <joint name="root_x" axis="1 0 0"/>
      <joint name="root_y" axis="0 1 0"/>
      <geom name="pointmass" type="sphere" size="0.01" mass="0.3" rgba="0.2 0.4 0.8 1"/>
      <site name="tip" pos="0 0 0" size="0.01"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="x" joint="root_x" gear="1" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="y" joint="root_y" gear="1" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
  <sensor>
    <framepos name="position" objtype="site" objname="tip"/>
  </sensor>
</mujoco>
