<!-- The Go1-class quadruped (go1.xml, included unchanged) with the sensors a real one
     has: a joint encoder and velocity on each of its 12 joints, an IMU at the trunk
     (site `imu`: gyro, accelerometer, orientation), and the trunk's position and velocity
     as a motion-capture system would give them. Each `noise` is the standard deviation of
     a reading (MuJoCo never adds it; the world of `mpc --estimate` does). -->
<mujoco model="go1-sensors">
  <include file="go1.xml"/>
  <sensor>
    <framepos name="trunk position" objtype="site" objname="imu" noise="0.005"/>
    <framequat name="trunk orientation" objtype="site" objname="imu" noise="0.005"/>
    <framelinvel name="trunk velocity" objtype="site" objname="imu" noise="0.05"/>
    <gyro name="trunk rate" site="imu" noise="0.05"/>
    <accelerometer name="trunk acceleration" site="imu" noise="0.5"/>
    <jointpos name="FR hip" joint="FR_hip_joint" noise="0.005"/>
    <jointpos name="FR thigh" joint="FR_thigh_joint" noise="0.005"/>
    <jointpos name="FR calf" joint="FR_calf_joint" noise="0.005"/>
    <jointpos name="FL hip" joint="FL_hip_joint" noise="0.005"/>
    <jointpos name="FL thigh" joint="FL_thigh_joint" noise="0.005"/>
    <jointpos name="FL calf" joint="FL_calf_joint" noise="0.005"/>
    <jointpos name="RR hip" joint="RR_hip_joint" noise="0.005"/>
    <jointpos name="RR thigh" joint="RR_thigh_joint" noise="0.005"/>
    <jointpos name="RR calf" joint="RR_calf_joint" noise="0.005"/>
    <jointpos name="RL hip" joint="RL_hip_joint" noise="0.005"/>
    <jointpos name="RL thigh" joint="RL_thigh_joint" noise="0.005"/>
    <jointpos name="RL calf" joint="RL_calf_joint" noise="0.005"/>
    <jointvel name="FR hip rate" joint="FR_hip_joint" noise="0.1"/>
    <jointvel name="FR thigh rate" joint="FR_thigh_joint" noise="0.1"/>
    <jointvel name="FR calf rate" joint="FR_calf_joint" noise="0.1"/>
    <jointvel name="FL hip rate" joint="FL_hip_joint" noise="0.1"/>
    <jointvel name="FL thigh rate" joint="FL_thigh_joint" noise="0.1"/>
    <jointvel name="FL calf rate" joint="FL_calf_joint" noise="0.1"/>
    <jointvel name="RR hip rate" joint="RR_hip_joint" noise="0.1"/>
    <jointvel name="RR thigh rate" joint="RR_thigh_joint" noise="0.1"/>
    <jointvel name="RR calf rate" joint="RR_calf_joint" noise="0.1"/>
    <jointvel name="RL hip rate" joint="RL_hip_joint" noise="0.1"/>
    <jointvel name="RL thigh rate" joint="RL_thigh_joint" noise="0.1"/>
    <jointvel name="RL calf rate" joint="RL_calf_joint" noise="0.1"/>
  </sensor>
</mujoco>
