<!--
  Unitree H1-class humanoid, self-contained scene (robot + floor + lights).

  Figures from MuJoCo Menagerie's unitree_h1 (BSD-3-Clause) and Unitree's
  published specifications: link masses, inertias and frames, joint axes and
  ranges, motor torque limits, collision primitives, names and the `home`
  keyframe. The source model (Copyright (c) 2016-2023 HangZhou YuShu
  TECHNOLOGY CO.,LTD. "Unitree Robotics", adapted for MuJoCo Menagerie by
  Google DeepMind) is distributed under the BSD-3-Clause license; keep this
  note with the file.

  Differences from Menagerie: visual meshes are left out (collision geoms are
  massless there and here; all mass comes from the explicit <inertial>s), the
  floor, lights and the `home` keyframe (Menagerie keeps it in scene.xml) live
  in this one file. Names (bodies, joints, actuators, named geoms, site `imu`,
  keyframe `home`) are Menagerie's. 19 torque motors, ctrl in N m.
  Loads on MuJoCo 2.2.2 and on 3.x / 4.x.
-->
<mujoco model="h1">
  <compiler angle="radian" autolimits="true"/>

  <option timestep="0.002"/>

  <statistic meansize="0.05" center="0 0 1" extent="1.8"/>

  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="160" elevation="-20"/>
  </visual>

  <default>
    <default class="h1">
      <joint damping="1" armature="0.1"/>
      <!-- shapes only collide; they carry no mass -->
      <geom mass="0" density="0" rgba="0.2 0.2 0.2 1"/>
      <site size="0.001" rgba="0.5 0.5 0.5 0.3" group="4"/>
      <!-- each sole: heel, mid and toe-bar capsules -->
      <default class="sole">
        <geom type="capsule" size="0.014"/>
        <default class="heel">
          <geom fromto="-0.035 0 -0.056 0.02 0 -0.045"/>
        </default>
        <default class="midfoot">
          <geom fromto="0.02 0 -0.045 0.115 0 -0.056"/>
        </default>
        <default class="toe">
          <geom fromto="0.14 -0.03 -0.056 0.14 0.03 -0.056"/>
        </default>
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
    <light name="top" pos="0 0 3.5" dir="0 0 -1"/>
    <light name="spotlight" mode="targetbodycom" target="torso_link" pos="2 0 2.5"/>

    <!-- pelvis: 5.39 kg floating base; legs hang from it, torso turns on it -->
    <body name="pelvis" pos="0 0 1.06" childclass="h1">
      <freejoint/>
      <inertial mass="5.39" pos="-0.0002 4e-05 -0.04522"
                quat="0.498303 0.499454 -0.500496 0.501741"
                diaginertia="0.0490211 0.0445821 0.00824619"/>

      <!-- ===== left leg ===== -->
      <body name="left_hip_yaw_link" pos="0 0.0875 -0.1742">
        <joint name="left_hip_yaw" axis="0 0 1" range="-0.43 0.43"/>
        <inertial mass="2.244" pos="-0.04923 0.0001 0.0072"
                  quat="0.69699 0.219193 0.233287 0.641667"
                  diaginertia="0.00304494 0.00296885 0.00189201"/>
        <geom type="cylinder" size="0.06 0.035" pos="-0.067 0 0" quat="0.707123 0 0.70709 0"/>
        <body name="left_hip_roll_link" pos="0.039468 0 0">
          <joint name="left_hip_roll" axis="1 0 0" range="-0.43 0.43"/>
          <inertial mass="2.232" pos="-0.0058 -0.00319 -9e-05"
                    quat="0.0438242 0.70721 -0.0729075 0.701867"
                    diaginertia="0.00243264 0.00225325 0.00205492"/>
          <geom type="cylinder" size="0.05 0.03" pos="0 -0.02 0" quat="1 1 0 0"/>
          <body name="left_hip_pitch_link" pos="0 0.11536 0">
            <joint name="left_hip_pitch" axis="0 1 0" range="-1.57 1.57"/>
            <inertial mass="4.152" pos="0.00746 -0.02346 -0.08193"
                      quat="0.979828 0.0513522 -0.0169854 -0.192382"
                      diaginertia="0.0829503 0.0821457 0.00510909"/>
            <geom type="capsule" size="0.03" fromto="0.02 0 -0.4 -0.02 0 0.02"/>
            <geom type="capsule" size="0.03" fromto="0.02 0 -0.4 0.02 0 0.02"/>
            <geom type="cylinder" size="0.05 0.02" pos="0 -0.07 0" quat="1 1 0 0"/>
            <body name="left_knee_link" pos="0 0 -0.4">
              <joint name="left_knee" axis="0 1 0" range="-0.26 2.05"/>
              <inertial mass="1.721" pos="-0.00136 -0.00512 -0.1384"
                        quat="0.626132 -0.034227 -0.0416277 0.777852"
                        diaginertia="0.0125237 0.0123104 0.0019428"/>
              <geom type="capsule" size="0.025" fromto="0.02 0 -0.4 0.02 0 0"/>
              <geom type="sphere" size="0.05" pos="0 0 -0.115"/>
              <body name="left_ankle_link" pos="0 0 -0.4">
                <joint name="left_ankle" axis="0 1 0" range="-0.87 0.52"/>
                <inertial mass="0.446" pos="0.06722 0.00015 -0.04497"
                          quat="0.489101 0.503197 0.565782 0.432972"
                          diaginertia="0.00220848 0.00218961 0.000214202"/>
                <geom class="heel"/>
                <geom class="midfoot"/>
                <geom class="toe"/>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- ===== right leg (mirror of the left in y) ===== -->
      <body name="right_hip_yaw_link" pos="0 -0.0875 -0.1742">
        <joint name="right_hip_yaw" axis="0 0 1" range="-0.43 0.43"/>
        <inertial mass="2.244" pos="-0.04923 -0.0001 0.0072"
                  quat="0.641667 0.233287 0.219193 0.69699"
                  diaginertia="0.00304494 0.00296885 0.00189201"/>
        <geom type="cylinder" size="0.06 0.035" pos="-0.067 0 0" quat="0.707123 0 0.70709 0"/>
        <body name="right_hip_roll_link" pos="0.039468 0 0">
          <joint name="right_hip_roll" axis="1 0 0" range="-0.43 0.43"/>
          <inertial mass="2.232" pos="-0.0058 0.00319 -9e-05"
                    quat="-0.0438242 0.70721 0.0729075 0.701867"
                    diaginertia="0.00243264 0.00225325 0.00205492"/>
          <geom type="cylinder" size="0.05 0.03" pos="0 0.02 0" quat="1 1 0 0"/>
          <body name="right_hip_pitch_link" pos="0 -0.11536 0">
            <joint name="right_hip_pitch" axis="0 1 0" range="-1.57 1.57"/>
            <inertial mass="4.152" pos="0.00746 0.02346 -0.08193"
                      quat="0.979828 -0.0513522 -0.0169854 0.192382"
                      diaginertia="0.0829503 0.0821457 0.00510909"/>
            <geom type="capsule" size="0.03" fromto="0.02 0 -0.4 -0.02 0 0.02"/>
            <geom type="capsule" size="0.03" fromto="0.02 0 -0.4 0.02 0 0.02"/>
            <geom type="cylinder" size="0.05 0.02" pos="0 0.07 0" quat="1 1 0 0"/>
            <body name="right_knee_link" pos="0 0 -0.4">
              <joint name="right_knee" axis="0 1 0" range="-0.26 2.05"/>
              <inertial mass="1.721" pos="-0.00136 0.00512 -0.1384"
                        quat="0.777852 -0.0416277 -0.034227 0.626132"
                        diaginertia="0.0125237 0.0123104 0.0019428"/>
              <geom type="capsule" size="0.025" fromto="0.02 0 -0.4 0.02 0 0"/>
              <geom type="sphere" size="0.05" pos="0 0 -0.115"/>
              <body name="right_ankle_link" pos="0 0 -0.4">
                <joint name="right_ankle" axis="0 1 0" range="-0.87 0.52"/>
                <inertial mass="0.446" pos="0.06722 -0.00015 -0.04497"
                          quat="0.432972 0.565782 0.503197 0.489101"
                          diaginertia="0.00220848 0.00218961 0.000214202"/>
                <geom class="heel"/>
                <geom class="midfoot"/>
                <geom class="toe"/>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- ===== torso (17.789 kg, yaw joint on the pelvis) with head and arms ===== -->
      <body name="torso_link">
        <joint name="torso" axis="0 0 1" range="-2.35 2.35"/>
        <inertial mass="17.789" pos="0.000489 0.002797 0.20484"
                  quat="0.999989 -0.00130808 -0.00282289 -0.00349105"
                  diaginertia="0.487315 0.409628 0.127837"/>
        <geom name="head" type="capsule" size="0.06" fromto="0.05 0 0.68 0.05 0 0.6"/>
        <geom name="helmet" type="sphere" size="0.073" pos="0.045 0 0.68"/>
        <geom name="torso" type="box" size="0.07 0.1 0.22" pos="0 0 0.25"/>
        <geom name="hip" type="capsule" size="0.05" fromto="0 -0.1 -0.05 0 0.1 -0.05"/>
        <site name="imu" pos="-0.04452 -0.01891 0.27756"/>

        <!-- left arm -->
        <body name="left_shoulder_pitch_link" pos="0.0055 0.15535 0.42999" quat="0.976296 0.216438 0 0">
          <joint name="left_shoulder_pitch" axis="0 1 0" range="-2.87 2.87"/>
          <inertial mass="1.033" pos="0.005045 0.053657 -0.015715"
                    quat="0.814858 0.579236 -0.0201072 -0.00936488"
                    diaginertia="0.00129936 0.000987113 0.000858198"/>
          <body name="left_shoulder_roll_link" pos="-0.0055 0.0565 -0.0165" quat="0.976296 -0.216438 0 0">
            <joint name="left_shoulder_roll" axis="1 0 0" range="-0.34 3.11"/>
            <inertial mass="0.793" pos="0.000679 0.00115 -0.094076"
                      quat="0.732491 0.00917179 0.0766656 0.676384"
                      diaginertia="0.00170388 0.00158256 0.00100336"/>
            <geom name="left_shoulder" type="capsule" size="0.04" fromto="0 0.01 0.008 0 -0.07 -0.02"/>
            <body name="left_shoulder_yaw_link" pos="0 0 -0.1343">
              <joint name="left_shoulder_yaw" axis="0 0 1" range="-1.3 4.45"/>
              <inertial mass="0.839" pos="0.01365 0.002767 -0.16266"
                        quat="0.703042 -0.0331229 -0.0473362 0.708798"
                        diaginertia="0.00408038 0.00370367 0.000622687"/>
              <geom type="capsule" size="0.03" fromto="0 0 0.15 0 0 -0.2"/>
              <body name="left_elbow_link" pos="0.0185 0 -0.198">
                <joint name="left_elbow" axis="0 1 0" range="-1.25 2.61"/>
                <inertial mass="0.669" pos="0.15908 -0.000144 -0.015776"
                          quat="0.0765232 0.720327 0.0853116 0.684102"
                          diaginertia="0.00601829 0.00600579 0.000408305"/>
                <geom type="capsule" size="0.025" fromto="0 0 0 0.28 0 -0.015"/>
                <geom type="sphere" size="0.033" pos="0.28 0 -0.015"/>
              </body>
            </body>
          </body>
        </body>

        <!-- right arm -->
        <body name="right_shoulder_pitch_link" pos="0.0055 -0.15535 0.42999" quat="0.976296 -0.216438 0 0">
          <joint name="right_shoulder_pitch" axis="0 1 0" range="-2.87 2.87"/>
          <inertial mass="1.033" pos="0.005045 -0.053657 -0.015715"
                    quat="0.579236 0.814858 0.00936488 0.0201072"
                    diaginertia="0.00129936 0.000987113 0.000858198"/>
          <body name="right_shoulder_roll_link" pos="-0.0055 -0.0565 -0.0165" quat="0.976296 0.216438 0 0">
            <joint name="right_shoulder_roll" axis="1 0 0" range="-3.11 0.34"/>
            <inertial mass="0.793" pos="0.000679 -0.00115 -0.094076"
                      quat="0.676384 0.0766656 0.00917179 0.732491"
                      diaginertia="0.00170388 0.00158256 0.00100336"/>
            <geom name="right_shoulder" type="capsule" size="0.04" fromto="0 -0.01 0.008 0 0.07 -0.02"/>
            <body name="right_shoulder_yaw_link" pos="0 0 -0.1343">
              <joint name="right_shoulder_yaw" axis="0 0 1" range="-4.45 1.3"/>
              <inertial mass="0.839" pos="0.01365 -0.002767 -0.16266"
                        quat="0.708798 -0.0473362 -0.0331229 0.703042"
                        diaginertia="0.00408038 0.00370367 0.000622687"/>
              <geom type="capsule" size="0.03" fromto="0 0 0.15 0 0 -0.2"/>
              <body name="right_elbow_link" pos="0.0185 0 -0.198">
                <joint name="right_elbow" axis="0 1 0" range="-1.25 2.61"/>
                <inertial mass="0.669" pos="0.15908 0.000144 -0.015776"
                          quat="-0.0765232 0.720327 -0.0853116 0.684102"
                          diaginertia="0.00601829 0.00600579 0.000408305"/>
                <geom type="capsule" size="0.025" fromto="0 0 0 0.28 0 -0.015"/>
                <geom type="sphere" size="0.033" pos="0.28 0 -0.015"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <!-- the shoulder capsules sit inside the torso box -->
    <exclude body1="torso_link" body2="left_shoulder_roll_link"/>
    <exclude body1="torso_link" body2="right_shoulder_roll_link"/>
  </contact>

  <!-- 19 direct-torque motors (gear 1), limits = Unitree's peak joint torques -->
  <actuator>
    <motor name="left_hip_yaw"         joint="left_hip_yaw"         ctrlrange="-200 200"/>
    <motor name="left_hip_roll"        joint="left_hip_roll"        ctrlrange="-200 200"/>
    <motor name="left_hip_pitch"       joint="left_hip_pitch"       ctrlrange="-200 200"/>
    <motor name="left_knee"            joint="left_knee"            ctrlrange="-300 300"/>
    <motor name="left_ankle"           joint="left_ankle"           ctrlrange="-40 40"/>
    <motor name="right_hip_yaw"        joint="right_hip_yaw"        ctrlrange="-200 200"/>
    <motor name="right_hip_roll"       joint="right_hip_roll"       ctrlrange="-200 200"/>
    <motor name="right_hip_pitch"      joint="right_hip_pitch"      ctrlrange="-200 200"/>
    <motor name="right_knee"           joint="right_knee"           ctrlrange="-300 300"/>
    <motor name="right_ankle"          joint="right_ankle"          ctrlrange="-40 40"/>
    <motor name="torso"                joint="torso"                ctrlrange="-200 200"/>
    <motor name="left_shoulder_pitch"  joint="left_shoulder_pitch"  ctrlrange="-40 40"/>
    <motor name="left_shoulder_roll"   joint="left_shoulder_roll"   ctrlrange="-40 40"/>
    <motor name="left_shoulder_yaw"    joint="left_shoulder_yaw"    ctrlrange="-18 18"/>
    <motor name="left_elbow"           joint="left_elbow"           ctrlrange="-18 18"/>
    <motor name="right_shoulder_pitch" joint="right_shoulder_pitch" ctrlrange="-40 40"/>
    <motor name="right_shoulder_roll"  joint="right_shoulder_roll"  ctrlrange="-40 40"/>
    <motor name="right_shoulder_yaw"   joint="right_shoulder_yaw"   ctrlrange="-18 18"/>
    <motor name="right_elbow"          joint="right_elbow"          ctrlrange="-18 18"/>
  </actuator>

  <keyframe>
    <!-- standing with knees slightly bent, arms down (Menagerie's scene.xml) -->
    <key name="home"
         qpos="0 0 0.98  1 0 0 0
               0 0 -0.4 0.8 -0.4
               0 0 -0.4 0.8 -0.4
               0
               0 0 0 0
               0 0 0 0"/>
  </keyframe>
</mujoco>
