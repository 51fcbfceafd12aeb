<!-- The chapter's cartpole (cartpole.xml, included unchanged) with the sensors a real one
     would have: each joint's encoder and velocity, each with its `noise` (the standard
     deviation of a reading; MuJoCo never adds it, the world of `mpc --estimate` does). -->
<mujoco model="cartpole-sensors">
  <include file="cartpole.xml"/>
  <sensor>
    <jointpos name="cart x" joint="slider" noise="0.01"/>
    <jointpos name="pole angle" joint="hinge" noise="0.01"/>
    <jointvel name="cart speed" joint="slider" noise="0.2"/>
    <jointvel name="pole rate" joint="hinge" noise="0.2"/>
  </sensor>
</mujoco>
