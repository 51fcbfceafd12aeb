<!--
  mpc-core/models/go1.xml with contacts for the feet alone (a planner's model, MJPC's
  tip for the H1): every link geom contype=0 conaffinity=0, each foot contype=1
  conaffinity=0, so only foot-floor pairs collide. Measured as a --plan-model in
  docs/task-files.md ("What the clock asks of the planner").

  Unitree Go1-class quadruped, self-contained scene (robot + floor + lights).

  Figures from MuJoCo Menagerie's unitree_go1 (BSD-3-Clause) and Unitree's
  published specifications: link masses, inertias and frames, joint ranges,
  servo gains and torque limits, collision primitives, names and the `home`
  keyframe. The source model (Unitree Robotics' description, adapted for
  MuJoCo Menagerie by Google DeepMind) is distributed under the BSD-3-Clause
  license; keep this note with the file.

  Differences from Menagerie: visual meshes are left out (they carry no mass
  here, since every body has an explicit <inertial>, and never collide), so
  nothing outside this file is needed; the floor, lights and the extra `back`
  keyframe live in this one file. Names (bodies, joints, actuators, feet
  geoms/sites, sites, camera, keyframe `home`) are Menagerie's, so a task
  written against names also runs on Menagerie's unitree_go1/scene.xml.
  Loads on MuJoCo 2.2.2 and on 3.x / 4.x.
-->
<mujoco model="go1">
  <compiler angle="radian" autolimits="true"/>

  <option timestep="0.002" cone="elliptic" impratio="100"/>

  <statistic center="0 0 0.1" extent="0.8"/>

  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="120" elevation="-20"/>
  </visual>

  <default>
    <default class="go1">
      <!-- every link geom: low friction, thin margin, frictionless contact -->
      <geom friction="0.6" margin="0.001" condim="1" type="capsule" rgba="0.15 0.15 0.15 1" contype="0" conaffinity="0"/>
      <!-- pitch joints (thigh, knee) turn about y -->
      <joint axis="0 1 0" damping="2" armature="0.01" frictionloss="0.2"/>
      <!-- Go1 servo: stiff PD on position, 23.7 N m hip/thigh motors -->
      <position kp="100" forcerange="-23.7 23.7"/>
      <default class="abduction">
        <joint axis="1 0 0" damping="1" range="-0.863 0.863"/>
        <position ctrlrange="-0.863 0.863"/>
      </default>
      <default class="hip">
        <joint range="-0.686 4.501"/>
        <position ctrlrange="-0.686 4.501"/>
      </default>
      <default class="knee">
        <!-- knee motor geared 1.5x: 35.55 N m -->
        <joint range="-2.818 -0.888"/>
        <position forcerange="-35.55 35.55" ctrlrange="-2.818 -0.888"/>
      </default>
      <default class="foot">
        <geom type="sphere" size="0.023" pos="0 0 -0.213" priority="1" condim="6"
              friction="0.8 0.02 0.01" solimp="0.015 1 0.031" rgba="0.3 0.3 0.3 1" contype="1" conaffinity="0"/>
      </default>
    </default>
  </default>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0"
             width="512" height="3072"/>
    <texture name="groundplane" type="2d" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4"
             rgb2="0.1 0.2 0.3" markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="groundplane" texture="groundplane" texuniform="true" texrepeat="5 5"
              reflectance="0.2"/>
  </asset>

  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" material="groundplane"/>
    <light name="top" pos="0 0 1.5" dir="0 0 -1"/>
    <light name="spotlight" mode="targetbodycom" target="trunk" pos="0 -1 2"/>

    <!-- trunk: 5.204 kg, frame at the geometric centre of the body shell -->
    <body name="trunk" pos="0 0 0.445" childclass="go1">
      <freejoint/>
      <inertial mass="5.204" pos="0.0223 0.002 -0.0005"
                quat="-0.00342088 0.705204 0.000106698 0.708996"
                diaginertia="0.0716565 0.0630105 0.0168101"/>
      <camera name="tracking" mode="trackcom" pos="0 -1 0.8" xyaxes="1 0 0 0 1 1"/>
      <!-- site order as in Menagerie: head, imu, then the four feet -->
      <site name="head" pos="0.3 0 0" size="0.02" rgba="1 0 0 1" group="5"/>
      <site name="imu" pos="0 0 0"/>
      <!-- shell: central box flanked by two long cylinders along x -->
      <geom type="box" size="0.125 0.04 0.057"/>
      <geom type="cylinder" size="0.058 0.125" pos="0 -0.04 0" quat="1 0 1 0"/>
      <geom type="cylinder" size="0.058 0.125" pos="0 0.04 0" quat="1 0 1 0"/>
      <!-- head: front plate, two side bars, chin and brow bars -->
      <geom type="box" size="0.005 0.06 0.05" pos="0.25 0 0"/>
      <geom size="0.009 0.035" pos="0.25 0.06 -0.01"/>
      <geom size="0.009 0.035" pos="0.25 -0.06 -0.01"/>
      <geom size="0.01 0.06" pos="0.25 0 -0.05" quat="1 1 0 0"/>
      <geom size="0.021 0.052" pos="0.255 0 0.0355" quat="1 1 0 0"/>

      <!-- ===== front right leg ===== -->
      <body name="FR_hip" pos="0.1881 -0.04675 0">
        <joint name="FR_hip_joint" class="abduction"/>
        <inertial mass="0.68" pos="-0.0049166 0.00762615 -8.865e-05"
                  quat="0.507341 0.514169 0.495027 0.482891"
                  diaginertia="0.000734064 0.000468438 0.000398719"/>
        <geom type="cylinder" size="0.046 0.02" pos="0 -0.045 0" quat="1 1 0 0"/>
        <geom type="cylinder" size="0.031 0.02" pos="0 -0.065 0" quat="1 1 0 0"/>
        <body name="FR_thigh" pos="0 -0.08 0">
          <joint name="FR_thigh_joint" class="hip"/>
          <inertial mass="1.009" pos="-0.00304722 0.019315 -0.0305004"
                    quat="0.65243 -0.0272313 0.0775126 0.753383"
                    diaginertia="0.00478717 0.00460903 0.000709268"/>
          <geom size="0.015" fromto="-0.02 0 0 -0.02 0 -0.16"/>
          <geom size="0.015" fromto="0 0 0 -0.02 0 -0.1"/>
          <geom size="0.015" fromto="-0.02 0 -0.16 0 0 -0.2"/>
          <body name="FR_calf" pos="0 0 -0.213">
            <joint name="FR_calf_joint" class="knee"/>
            <inertial mass="0.195862" pos="0.00429862 0.000976676 -0.146197"
                      quat="0.691246 0.00357467 0.00511118 0.722592"
                      diaginertia="0.00149767 0.00148468 3.58427e-05"/>
            <geom size="0.01" fromto="0 0 0 0.02 0 -0.13"/>
            <geom size="0.01" fromto="0.02 0 -0.13 0 0 -0.2"/>
            <geom name="FR" class="foot"/>
            <site name="FR" type="sphere" pos="0 0 -0.213" size="0.023" group="5"/>
          </body>
        </body>
      </body>

      <!-- ===== front left leg ===== -->
      <body name="FL_hip" pos="0.1881 0.04675 0">
        <joint name="FL_hip_joint" class="abduction"/>
        <inertial mass="0.68" pos="-0.0049166 -0.00762615 -8.865e-05"
                  quat="0.482891 0.495027 0.514169 0.507341"
                  diaginertia="0.000734064 0.000468438 0.000398719"/>
        <geom type="cylinder" size="0.046 0.02" pos="0 0.045 0" quat="1 1 0 0"/>
        <geom type="cylinder" size="0.031 0.02" pos="0 0.065 0" quat="1 1 0 0"/>
        <body name="FL_thigh" pos="0 0.08 0">
          <joint name="FL_thigh_joint" class="hip"/>
          <inertial mass="1.009" pos="-0.00304722 -0.019315 -0.0305004"
                    quat="0.753383 0.0775126 -0.0272313 0.65243"
                    diaginertia="0.00478717 0.00460903 0.000709268"/>
          <geom size="0.015" fromto="-0.02 0 0 -0.02 0 -0.16"/>
          <geom size="0.015" fromto="0 0 0 -0.02 0 -0.1"/>
          <geom size="0.015" fromto="-0.02 0 -0.16 0 0 -0.2"/>
          <body name="FL_calf" pos="0 0 -0.213">
            <joint name="FL_calf_joint" class="knee"/>
            <inertial mass="0.195862" pos="0.00429862 0.000976676 -0.146197"
                      quat="0.691246 0.00357467 0.00511118 0.722592"
                      diaginertia="0.00149767 0.00148468 3.58427e-05"/>
            <geom size="0.01" fromto="0 0 0 0.02 0 -0.13"/>
            <geom size="0.01" fromto="0.02 0 -0.13 0 0 -0.2"/>
            <geom name="FL" class="foot"/>
            <site name="FL" type="sphere" pos="0 0 -0.213" size="0.023" group="5"/>
          </body>
        </body>
      </body>

      <!-- ===== rear right leg ===== -->
      <body name="RR_hip" pos="-0.1881 -0.04675 0">
        <joint name="RR_hip_joint" class="abduction"/>
        <inertial mass="0.68" pos="0.0049166 0.00762615 -8.865e-05"
                  quat="0.495027 0.482891 0.507341 0.514169"
                  diaginertia="0.000734064 0.000468438 0.000398719"/>
        <geom type="cylinder" size="0.046 0.02" pos="0 -0.045 0" quat="1 1 0 0"/>
        <geom type="cylinder" size="0.031 0.02" pos="0 -0.065 0" quat="1 1 0 0"/>
        <geom type="cylinder" size="0.046 0.02" quat="1 1 0 0"/>
        <body name="RR_thigh" pos="0 -0.08 0">
          <joint name="RR_thigh_joint" class="hip"/>
          <inertial mass="1.009" pos="-0.00304722 0.019315 -0.0305004"
                    quat="0.65243 -0.0272313 0.0775126 0.753383"
                    diaginertia="0.00478717 0.00460903 0.000709268"/>
          <geom size="0.015" fromto="-0.02 0 0 -0.02 0 -0.16"/>
          <geom size="0.015" fromto="0 0 0 -0.02 0 -0.1"/>
          <geom size="0.015" fromto="-0.02 0 -0.16 0 0 -0.2"/>
          <body name="RR_calf" pos="0 0 -0.213">
            <joint name="RR_calf_joint" class="knee"/>
            <inertial mass="0.195862" pos="0.00429862 0.000976676 -0.146197"
                      quat="0.691246 0.00357467 0.00511118 0.722592"
                      diaginertia="0.00149767 0.00148468 3.58427e-05"/>
            <geom size="0.01" fromto="0 0 0 0.02 0 -0.13"/>
            <geom size="0.01" fromto="0.02 0 -0.13 0 0 -0.2"/>
            <geom name="RR" class="foot"/>
            <site name="RR" type="sphere" pos="0 0 -0.213" size="0.023" group="5"/>
          </body>
        </body>
      </body>

      <!-- ===== rear left leg ===== -->
      <body name="RL_hip" pos="-0.1881 0.04675 0">
        <joint name="RL_hip_joint" class="abduction"/>
        <inertial mass="0.68" pos="0.0049166 -0.00762615 -8.865e-05"
                  quat="0.514169 0.507341 0.482891 0.495027"
                  diaginertia="0.000734064 0.000468438 0.000398719"/>
        <geom type="cylinder" size="0.046 0.02" pos="0 0.045 0" quat="1 1 0 0"/>
        <geom type="cylinder" size="0.031 0.02" pos="0 0.065 0" quat="1 1 0 0"/>
        <geom type="cylinder" size="0.046 0.02" quat="1 1 0 0"/>
        <body name="RL_thigh" pos="0 0.08 0">
          <joint name="RL_thigh_joint" class="hip"/>
          <inertial mass="1.009" pos="-0.00304722 -0.019315 -0.0305004"
                    quat="0.753383 0.0775126 -0.0272313 0.65243"
                    diaginertia="0.00478717 0.00460903 0.000709268"/>
          <geom size="0.015" fromto="-0.02 0 0 -0.02 0 -0.16"/>
          <geom size="0.015" fromto="0 0 0 -0.02 0 -0.1"/>
          <geom size="0.015" fromto="-0.02 0 -0.16 0 0 -0.2"/>
          <body name="RL_calf" pos="0 0 -0.213">
            <joint name="RL_calf_joint" class="knee"/>
            <inertial mass="0.195862" pos="0.00429862 0.000976676 -0.146197"
                      quat="0.691246 0.00357467 0.00511118 0.722592"
                      diaginertia="0.00149767 0.00148468 3.58427e-05"/>
            <geom size="0.01" fromto="0 0 0 0.02 0 -0.13"/>
            <geom size="0.01" fromto="0.02 0 -0.13 0 0 -0.2"/>
            <geom name="RL" class="foot"/>
            <site name="RL" type="sphere" pos="0 0 -0.213" size="0.023" group="5"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- 12 position servos, same order as the joints (FR, FL, RR, RL; hip, thigh, calf) -->
  <actuator>
    <position name="FR_hip"   joint="FR_hip_joint"   class="abduction"/>
    <position name="FR_thigh" joint="FR_thigh_joint" class="hip"/>
    <position name="FR_calf"  joint="FR_calf_joint"  class="knee"/>
    <position name="FL_hip"   joint="FL_hip_joint"   class="abduction"/>
    <position name="FL_thigh" joint="FL_thigh_joint" class="hip"/>
    <position name="FL_calf"  joint="FL_calf_joint"  class="knee"/>
    <position name="RR_hip"   joint="RR_hip_joint"   class="abduction"/>
    <position name="RR_thigh" joint="RR_thigh_joint" class="hip"/>
    <position name="RR_calf"  joint="RR_calf_joint"  class="knee"/>
    <position name="RL_hip"   joint="RL_hip_joint"   class="abduction"/>
    <position name="RL_thigh" joint="RL_thigh_joint" class="hip"/>
    <position name="RL_calf"  joint="RL_calf_joint"  class="knee"/>
  </actuator>

  <keyframe>
    <!-- standing, as in Menagerie -->
    <key name="home"
         qpos="0 0 0.27  1 0 0 0
               0 0.9 -1.8  0 0.9 -1.8  0 0.9 -1.8  0 0.9 -1.8"
         ctrl="0 0.9 -1.8  0 0.9 -1.8  0 0.9 -1.8  0 0.9 -1.8"/>
    <!-- lying on its back, legs folded up, servos holding the fold: dropped
         from z = 0.15 upside down with ctrl = this ctrl and recorded after 8 s
         (MuJoCo 3.17); the trunk rests on its two side cylinders -->
    <key name="back"
         qpos="0 0 0.058885  -3.0564e-05 1 1.74367e-08 7.7258e-06
               -0.0070572 0.903523 -1.80225  0.00709566 0.903523 -1.80225
               -0.0070572 0.903523 -1.80225  0.00709566 0.903523 -1.80225"
         ctrl="0 0.9 -1.8  0 0.9 -1.8  0 0.9 -1.8  0 0.9 -1.8"/>
  </keyframe>
</mujoco>
