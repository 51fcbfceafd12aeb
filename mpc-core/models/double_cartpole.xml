<!-- Double cartpole swing-up (hydrax's double_cart_pole, dm_control's two_poles; written
     for this project). A 1 kg cart on an unlimited rail, two 0.1 kg, 1 m capsule poles in
     series on hinges about y, one motor on the cart (gear 20, ctrl in [-1, 1]).
     qpos: [slider (cart x, m), hinge_1 (lower pole from upright), hinge_2 (upper pole
     relative to the lower)]; all zero is both poles straight up, the task starts from
     hinge_1 = pi, hinge_2 = 0 (both hanging straight down). 10 ms Euler steps, no contacts. -->
<mujoco model="double_cartpole">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="Euler">
    <flag contact="disable"/>
  </option>
  <default>
    <joint type="hinge" axis="0 1 0" limited="false" damping="2e-6"/>
    <geom type="capsule" size="0.045" mass="0.1"/>
  </default>
  <worldbody>
    <light pos="0 -6 4" dir="0 1 -0.6"/>
    <geom name="rail" type="capsule" fromto="-4 0 0 4 0 0" size="0.02" rgba="0.5 0.5 0.5 1"/>
    <body name="cart" pos="0 0 0">
      <joint name="slider" type="slide" axis="1 0 0" damping="5e-4"/>
      <geom name="cart" type="box" size="0.2 0.15 0.1" mass="1" rgba="0.2 0.4 0.8 1"/>
      <body name="pole_1" pos="0 0 0">
        <joint name="hinge_1"/>
        <geom name="pole_1" fromto="0 0 0 0 0 1" rgba="0.9 0.5 0.1 1"/>
        <body name="pole_2" pos="0 0 1">
          <joint name="hinge_2"/>
          <geom name="pole_2" fromto="0 0 0 0 0 1" rgba="0.9 0.7 0.1 1"/>
          <site name="tip" pos="0 0 1" size="0.01"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="push" joint="slider" gear="20" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
