<!-- Cartpole swing-up, chapter 3.9. qpos: [slider (cart x, m), hinge (pole angle, rad)].
     hinge = 0 is the pole straight up, hinge = pi hanging down. 50 Hz control = 2 x 10 ms steps. -->
<mujoco model="cartpole">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="Euler">
    <flag contact="disable"/>
  </option>
  <worldbody>
    <light pos="0 -4 4" dir="0 1 -1"/>
    <geom name="rail" type="capsule" fromto="-4 0 0 4 0 0" size="0.02" rgba="0.5 0.5 0.5 1"/>
    <body name="cart" pos="0 0 0">
      <!-- no end stops: a +-1.8 m stop makes both planners lose the pole after catching it -->
      <joint name="slider" type="slide" axis="1 0 0" limited="false" damping="5e-4"/>
      <geom name="cart" type="box" size="0.2 0.15 0.1" mass="1" rgba="0.2 0.4 0.8 1"/>
      <body name="pole" pos="0 0 0">
        <joint name="hinge" type="hinge" axis="0 1 0" limited="false" damping="2e-6"/>
        <geom name="pole" type="capsule" fromto="0 0 0 0 0 1" size="0.045" mass="0.1" rgba="0.9 0.5 0.1 1"/>
        <site name="tip" pos="0 0 1" size="0.01"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="push" joint="slider" gear="10" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
