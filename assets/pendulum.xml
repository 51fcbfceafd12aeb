<!-- Torque-limited pendulum swing-up: the example task of examples/pendulum (issue 7).
     qpos: [hinge (rad)]. hinge = 0 is the model's rest pose, hanging straight DOWN;
     hinge = +-pi is straight up. 50 Hz control = 2 x 10 ms steps (the task's frame skip).

     Physics:
       bob      m = 1 kg point mass (explicit inertial, tiny own inertia) at l = 0.5 m
       rod      massless (mass 0 geom, drawn only)
       inertia  I = m l^2 + 1e-4 = 0.2501 kg m^2 about the hinge
       gravity  g = 9.81 m/s^2
       m g l    = 4.905 N m: the static torque needed to hold the pendulum horizontal
       motor    gear 2 x ctrlrange [-1, 1]  =>  max torque 2 N m = 0.41 m g l
     Too weak to lift it directly: a constant 2 N m from rest swings it only to ~49 deg
     (2 q = 4.905 (1 - cos q)), never past horizontal (that would need 0.64 m g l), so the
     planner must pump energy, swinging back and forth. Damping 0.01 N m s/rad. -->
<mujoco model="pendulum">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="Euler" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>
  <worldbody>
    <light pos="0 -3 3" dir="0 1 -1"/>
    <body name="pendulum" pos="0 0 0">
      <joint name="hinge" type="hinge" axis="0 1 0" limited="false" damping="0.01"/>
      <inertial pos="0 0 -0.5" mass="1" diaginertia="1e-4 1e-4 1e-4"/>
      <geom name="rod" type="capsule" fromto="0 0 0 0 0 -0.5" size="0.01" mass="0" rgba="0.5 0.5 0.5 1"/>
      <geom name="bob" type="sphere" pos="0 0 -0.5" size="0.05" mass="0" rgba="0.9 0.5 0.1 1"/>
      <site name="tip" pos="0 0 -0.5" size="0.01"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="torque" joint="hinge" gear="2" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
