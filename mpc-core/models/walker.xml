<!-- Planar walker. A torso capsule (0.6 m long) on three root joints in the x-z plane
     (slides rootz and rootx, hinge rooty), and two legs of thigh (0.45 m), leg (0.5 m)
     and foot (0.2 m) capsules on hip, knee and ankle hinges: 9 DOF. Six motors, gear 100
     at the hips, 50 at the knees and 20 at the ankles, ctrl in [-1, 1]. Density 1000:
     28.5 kg in all. Contacts between the body and the floor only (not leg on leg).
     The floor is a plane, endless for contacts, drawn 11 m each way (the size only
     frames the picture; 10 s at 1 m/s ends near x = 10). 5 ms Euler steps; 50 Hz
     control = 4 steps. It starts standing at rest, the torso's
     centre 1.3 m up. -->
<mujoco model="walker">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option timestep="0.005" integrator="Euler"/>
  <default>
    <joint type="hinge" axis="0 -1 0" limited="true" damping="0.1" armature="0.01"/>
    <geom type="capsule" density="1000" friction="0.7" contype="1" conaffinity="0" rgba="0.8 0.6 0.4 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1"/>
  </default>
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="11 1 0.1" conaffinity="1" rgba="0.85 0.85 0.85 1"/>
    <body name="torso" pos="0 0 1.3">
      <joint name="rootz" type="slide" axis="0 0 1" limited="false" damping="0" armature="0"/>
      <joint name="rootx" type="slide" axis="1 0 0" limited="false" damping="0" armature="0"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false" damping="0" armature="0"/>
      <geom name="torso" size="0.07 0.3"/>
      <body name="right_thigh" pos="0 -0.05 -0.3">
        <joint name="right_hip" range="-20 100"/>
        <geom name="right_thigh" pos="0 0 -0.225" size="0.05 0.225"/>
        <body name="right_leg" pos="0 0 -0.7">
          <joint name="right_knee" pos="0 0 0.25" range="-150 0"/>
          <geom name="right_leg" size="0.04 0.25"/>
          <body name="right_foot" pos="0.06 0 -0.25">
            <joint name="right_ankle" pos="-0.06 0 0" range="-45 45"/>
            <geom name="right_foot" zaxis="1 0 0" size="0.05 0.1"/>
          </body>
        </body>
      </body>
      <body name="left_thigh" pos="0 0.05 -0.3">
        <joint name="left_hip" range="-20 100"/>
        <geom name="left_thigh" pos="0 0 -0.225" size="0.05 0.225" rgba="0.7 0.5 0.3 1"/>
        <body name="left_leg" pos="0 0 -0.7">
          <joint name="left_knee" pos="0 0 0.25" range="-150 0"/>
          <geom name="left_leg" size="0.04 0.25" rgba="0.7 0.5 0.3 1"/>
          <body name="left_foot" pos="0.06 0 -0.25">
            <joint name="left_ankle" pos="-0.06 0 0" range="-45 45"/>
            <geom name="left_foot" zaxis="1 0 0" size="0.05 0.1" rgba="0.7 0.5 0.3 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="right_hip" joint="right_hip" gear="100"/>
    <motor name="right_knee" joint="right_knee" gear="50"/>
    <motor name="right_ankle" joint="right_ankle" gear="20"/>
    <motor name="left_hip" joint="left_hip" gear="100"/>
    <motor name="left_knee" joint="left_knee" gear="50"/>
    <motor name="left_ankle" joint="left_ankle" gear="20"/>
  </actuator>
</mujoco>
