<mujoco model="bathroom_train_19">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.55 0.42 0.3" rgb2="0.5 0.38 0.27" width="64" height="64"/>
    <material name="floor" texture="floor" texrepeat="2 2" texuniform="true"/>
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="toilet_bowl" file="toilet_bowl.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="0.9 0.75 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.1 1.75 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.65 1.4 0.05" material="floor" pos="1.5 1.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.65 1.4 0.05" material="wall" pos="1.5 1.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.6 0.05 1.25" material="wall" pos="1.5 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.55 0.05 1.25" material="wall" pos="3.05 0.45 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.05 1.45 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.03 1.45 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="2.985 1.78 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.35 0.05 1.25" material="wall" pos="3.05 2.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.6 0.05 1.25" material="wall" pos="1.5 2.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.35 0.05 1.25" material="wall" pos="-0.05 1.25 1.25" euler="0 0 -1.5708"/>
    <body name="ShowerGlass_0" pos="0.45 0.46 0" quat="1 0 0 0">
      <geom name="ShowerGlass_0_g0" type="box" group="1" size="0.45 0.45 0.04" pos="0 0 0.04" rgba="0.93 0.93 0.91 1"/>
      <geom name="ShowerGlass_0_g1" type="box" group="1" size="0.005 0.45 0.95" pos="0.445 0 1" rgba="0.75 0.85 0.9 0.35"/>
      <geom name="ShowerGlass_0_g2" type="box" group="1" size="0.45 0.005 0.95" pos="0 0.445 1" rgba="0.75 0.85 0.9 0.35"/>
      <geom name="ShowerGlass_0_g3" type="cylinder" group="1" size="0.06 0.01" pos="0 -0.33 1.9" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Toilet_0" pos="1.9037 0.37 0" quat="1 0 0 0">
      <geom name="Toilet_0_g0" type="mesh" group="1" pos="0 0.08 0" mesh="toilet_bowl" rgba="0.923 0.945 0.907 1"/>
      <geom name="Toilet_0_g1" type="ellipsoid" group="1" size="0.2 0.25 0.018" pos="0 0.08 0.41" rgba="0.923 0.945 0.907 1"/>
      <geom name="Toilet_0_g2" type="box" group="1" size="0.2 0.1 0.2" pos="0 -0.25 0.5" rgba="0.923 0.945 0.907 1"/>
      <geom name="Toilet_0_g3" type="box" group="1" size="0.21 0.11 0.015" pos="0 -0.25 0.715" rgba="0.923 0.945 0.907 1"/>
    </body>
    <body name="Sink_0" pos="1.231 2.24 0" quat="0 0 0 -1">
      <geom name="Sink_0_g0" type="box" group="1" size="0.39 0.22 0.395" pos="0 -0.03 0.415" rgba="0.742 0.66 0.493 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.4 0.25 0.02" pos="0 0 0.83" rgba="0.922 0.892 0.9 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.851" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.18 0.95" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.13 1.04" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mirror_0" pos="1.231 2.5 1.25" quat="0 0 0 -1">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.4 0.012 0.33631" pos="0 0.012 0.33631" rgba="0.917 0.891 0.909 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.37 0.003 0.30631" pos="0 0.026 0.33631" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="TowelHolder_0" pos="0 2.1204 1.0545" quat="0.70711 0 0 -0.70711">
      <geom name="TowelHolder_0_g0" type="box" group="1" size="0.012 0.04 0.02" pos="-0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g1" type="box" group="1" size="0.012 0.04 0.02" pos="0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g2" type="cylinder" group="1" size="0.01 0.3" pos="0 0.075 0.02" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Towel_0" pos="0 2.1204 1.0845" quat="0.70711 0 0 -0.70711">
      <geom name="Towel_0_g0" type="box" group="1" size="0.26 0.008 0.32" pos="0 0.06 -0.29" rgba="0.758 0.651 0.505 1"/>
      <geom name="Towel_0_g1" type="box" group="1" size="0.26 0.008 0.224" pos="0 0.09 -0.194" rgba="0.758 0.651 0.505 1"/>
    </body>
    <body name="ToiletPaperHanger_0" pos="2.3537 0 0.7" quat="1 0 0 0">
      <geom name="ToiletPaperHanger_0_g0" type="box" group="1" size="0.02 0.02 0.03" pos="-0.075 0.02 0.03" rgba="0.68 0.7 0.73 1"/>
      <geom name="ToiletPaperHanger_0_g1" type="cylinder" group="1" size="0.008 0.07" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="ToiletPaper_0" pos="2.3537 0 0.7" quat="1 0 0 0">
      <geom name="ToiletPaper_0_g0" type="cylinder" group="1" size="0.055 0.05" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="ToiletPaper_0_g1" type="cylinder" group="1" size="0.02 0.051" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.6 0.5 0.38 1"/>
    </body>
    <body name="HandTowelHolder_0" pos="3 0.4816 1.0584" quat="0.70711 0 0 0.70711">
      <geom name="HandTowelHolder_0_g0" type="box" group="1" size="0.012 0.04 0.02" pos="-0.12 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="HandTowelHolder_0_g1" type="box" group="1" size="0.012 0.04 0.02" pos="0.12 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="HandTowelHolder_0_g2" type="cylinder" group="1" size="0.01 0.12" pos="0 0.075 0.02" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="HandTowel_0" pos="3 0.4816 1.0884" quat="0.70711 0 0 0.70711">
      <geom name="HandTowel_0_g0" type="box" group="1" size="0.1 0.008 0.16" pos="0 0.06 -0.13" rgba="0.285 0.361 0.309 1"/>
      <geom name="HandTowel_0_g1" type="box" group="1" size="0.1 0.008 0.112" pos="0 0.09 -0.082" rgba="0.285 0.361 0.309 1"/>
    </body>
    <body name="Shelf_0" pos="0 1.0994 1.1257" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.765 0.68 0.525 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.375 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.395 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.345 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.435 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="3 2.1 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="SoapBar_0" pos="1.5378 2.1165 0.8498" quat="0.20911 -0.0001 -0.00033 0.97789">
      <geom name="SoapBar_0_g0" type="ellipsoid" group="1" size="0.045 0.03 0.016" pos="0 0 0.016" rgba="0.894 0.909 0.939 1"/>
    </body>
    <body name="SprayBottle_0" pos="0.9291 2.3342 0.85" quat="0.03492 1e-05 0 0.99939">
      <geom name="SprayBottle_0_g0" type="cylinder" group="1" size="0.038 0.09" pos="0 0 0.09" rgba="0.968 0.954 0.893 1"/>
      <geom name="SprayBottle_0_g1" type="cylinder" group="1" size="0.015 0.025" pos="0 0 0.205" rgba="0.93 0.93 0.91 1"/>
      <geom name="SprayBottle_0_g2" type="box" group="1" size="0.018 0.04 0.02" pos="0 0.015 0.245" rgba="0.233 0.577 0.849 1"/>
    </body>
    <body name="TissueBox_0" pos="0.0736 1.0434 1.1557" quat="0.71238 5e-05 5e-05 0.70179">
      <geom name="TissueBox_0_g0" type="box" group="1" size="0.12 0.065 0.0586" pos="0 0 0.0586" rgba="0.633 0.733 0.889 1"/>
      <geom name="TissueBox_0_g1" type="ellipsoid" group="1" size="0.04 0.025 0.025" pos="0 0 0.1172" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Watch_0" pos="0.1027 1.2909 1.1556" quat="0.27803 -0.00307 0.00076 0.96057">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.417 0.321 0.194 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Cup_0" pos="0.9295 2.2037 0.85" quat="0.96413 -6e-05 -6e-05 0.26542">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.569 0.306 0.728 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="ScrubBrush_0" pos="1.5359 2.2739 0.85" quat="0.04185 -2e-05 -4e-05 -0.99912">
      <geom name="ScrubBrush_0_g0" type="cylinder" group="1" size="0.06 0.06" pos="0 0 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="ScrubBrush_0_g1" type="cylinder" group="1" size="0.012 0.12" pos="0 0 0.22" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
