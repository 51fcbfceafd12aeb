<!-- A cart drawn from meshes, for the recording's mesh test and its screenshot: its hull
     is a box mesh (8 vertices, 12 triangles) on a slide joint, with a collision box in
     group 3 (hidden, as MuJoCo's viewer hides it); a wedge mesh (6 vertices, 8 triangles)
     is fixed to the world. The meshes are written inline, so the file stands alone. -->
<mujoco model="mesh cart">
  <option timestep="0.01"/>
  <asset>
    <mesh name="hull"
          vertex="-0.1 -0.05 -0.03  -0.1 -0.05 0.03  -0.1 0.05 -0.03  -0.1 0.05 0.03
                  0.1 -0.05 -0.03  0.1 -0.05 0.03  0.1 0.05 -0.03  0.1 0.05 0.03"
          face="0 3 2  0 1 3  4 6 7  4 7 5  0 4 5  0 5 1  2 7 6  2 3 7  0 6 4  0 2 6  1 5 7  1 7 3"/>
    <mesh name="wedge"
          vertex="0 -0.2 0  0.4 -0.2 0  0 -0.2 0.2  0 0.2 0  0.4 0.2 0  0 0.2 0.2"
          face="0 1 2  3 5 4  0 4 1  0 3 4  0 5 3  0 2 5  1 5 2  1 4 5"/>
  </asset>
  <worldbody>
    <light pos="0 0 2"/>
    <geom name="floor" type="plane" size="1 1 0.05" rgba="0.8 0.8 0.8 1"/>
    <geom name="ramp" type="mesh" mesh="wedge" pos="0.5 0 0" rgba="0.3 0.5 0.8 1"/>
    <body name="cart" pos="0 0 0.05">
      <joint name="slide" type="slide" axis="1 0 0" damping="1"/>
      <geom name="hull" type="mesh" mesh="hull" rgba="0.9 0.4 0.1 1" contype="0" conaffinity="0"/>
      <geom name="collision" type="box" size="0.1 0.05 0.03" group="3" rgba="1 0 0 1"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="push" joint="slide" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
