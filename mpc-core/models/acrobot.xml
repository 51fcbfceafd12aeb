<!-- Acrobot swing-up (dm_control's and MJPC's acrobot, written for this project). Two
     1 m, 1 kg capsule links on hinges about y; the shoulder is passive, the elbow has the
     only motor (gear 2, ctrl in [-1, 1], so at most 2 N m). Joint damping 0.05.
     qpos: [shoulder, elbow]; shoulder = 0 with elbow = 0 is both links straight up, the
     task starts from shoulder = pi (hanging straight down). 10 ms Euler steps, no contacts;
     MuJoCo computes the energy, which the task's cost reads. -->
<mujoco model="acrobot">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="Euler">
    <flag contact="disable" energy="enable"/>
  </option>
  <default>
    <joint type="hinge" axis="0 1 0" damping="0.05" limited="false"/>
    <geom type="capsule" size="0.05" mass="1"/>
  </default>
  <worldbody>
    <light pos="0 -6 4" dir="0 1 -0.6"/>
    <geom name="floor" type="plane" pos="0 0 -2.2" size="3 3 0.1" rgba="0.9 0.9 0.9 1"/>
    <geom name="post" type="cylinder" fromto="0 0.1 -2.2 0 0.1 0" size="0.03" mass="0" rgba="0.5 0.5 0.5 1"/>
    <site name="target" pos="0 0 2" size="0.05" rgba="0.2 0.8 0.2 0.5"/>
    <body name="upper_arm" pos="0 0 0">
      <joint name="shoulder"/>
      <geom name="upper_arm" fromto="0 0 0 0 0 1" rgba="0.2 0.4 0.8 1"/>
      <body name="lower_arm" pos="0 0 1">
        <joint name="elbow"/>
        <geom name="lower_arm" fromto="0 0 0 0 0 1" rgba="0.9 0.5 0.1 1"/>
        <site name="tip" pos="0 0 1" size="0.02"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="elbow" joint="elbow" gear="2" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
