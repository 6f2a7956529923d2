<mujoco model="bathroom_train_16">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.8 0.8 0.78 1"/>
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="toilet_bowl" file="toilet_bowl.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="0.825 0.75 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="1.925 1.75 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.525 1.4 0.05" material="floor" pos="1.375 1.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.525 1.4 0.05" material="wall" pos="1.375 1.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.475 0.05 1.25" material="wall" pos="1.375 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.35 0.05 1.25" material="wall" pos="2.8 1.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.475 0.05 1.25" material="wall" pos="1.375 2.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.54 0.05 1.25" material="wall" pos="-0.05 2.06 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 1.07 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 1.07 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 0.74 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.36 0.05 1.25" material="wall" pos="-0.05 0.26 1.25" euler="0 0 -1.5708"/>
    <body name="ShowerGlass_0" pos="2.25 2.04 0" quat="0 0 0 -1">
      <geom name="ShowerGlass_0_g0" type="box" group="1" size="0.45 0.45 0.04" pos="0 0 0.04" rgba="0.93 0.93 0.91 1"/>
      <geom name="ShowerGlass_0_g1" type="box" group="1" size="0.005 0.45 0.95" pos="0.445 0 1" rgba="0.75 0.85 0.9 0.35"/>
      <geom name="ShowerGlass_0_g2" type="box" group="1" size="0.45 0.005 0.95" pos="0 0.445 1" rgba="0.75 0.85 0.9 0.35"/>
      <geom name="ShowerGlass_0_g3" type="cylinder" group="1" size="0.06 0.01" pos="0 -0.33 1.9" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Toilet_0" pos="2.5078 0.37 0" quat="1 0 0 0">
      <geom name="Toilet_0_g0" type="mesh" group="1" pos="0 0.08 0" mesh="toilet_bowl" rgba="0.94 0.942 0.923 1"/>
      <geom name="Toilet_0_g1" type="ellipsoid" group="1" size="0.2 0.25 0.018" pos="0 0.08 0.41" rgba="0.94 0.942 0.923 1"/>
      <geom name="Toilet_0_g2" type="box" group="1" size="0.2 0.1 0.2" pos="0 -0.25 0.5" rgba="0.94 0.942 0.923 1"/>
      <geom name="Toilet_0_g3" type="box" group="1" size="0.21 0.11 0.015" pos="0 -0.25 0.715" rgba="0.94 0.942 0.923 1"/>
    </body>
    <body name="Sink_0" pos="1.3142 0.26 0" quat="1 0 0 0">
      <geom name="Sink_0_g0" type="box" group="1" size="0.29 0.22 0.395" pos="0 -0.03 0.415" rgba="0.556 0.372 0.246 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.3 0.25 0.02" pos="0 0 0.83" rgba="0.279 0.262 0.306 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.18 0.16 0.004" pos="0 0.02 0.851" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.18 0.95" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.13 1.04" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mirror_0" pos="1.3142 0 1.25" quat="1 0 0 0">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.30116" pos="0 0.012 0.30116" rgba="0.654 0.711 0.714 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.27116" pos="0 0.026 0.30116" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="TowelHolder_0" pos="1.3813 2.5 1.2908" quat="0 0 0 -1">
      <geom name="TowelHolder_0_g0" type="box" group="1" size="0.012 0.04 0.02" pos="-0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g1" type="box" group="1" size="0.012 0.04 0.02" pos="0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g2" type="cylinder" group="1" size="0.01 0.3" pos="0 0.075 0.02" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Towel_0" pos="1.3813 2.5 1.3208" quat="0 0 0 -1">
      <geom name="Towel_0_g0" type="box" group="1" size="0.26 0.008 0.32" pos="0 0.06 -0.29" rgba="0.27 0.299 0.39 1"/>
      <geom name="Towel_0_g1" type="box" group="1" size="0.26 0.008 0.224" pos="0 0.09 -0.194" rgba="0.27 0.299 0.39 1"/>
    </body>
    <body name="ToiletPaperHanger_0" pos="2.0578 0 0.7" quat="1 0 0 0">
      <geom name="ToiletPaperHanger_0_g0" type="box" group="1" size="0.02 0.02 0.03" pos="-0.075 0.02 0.03" rgba="0.68 0.7 0.73 1"/>
      <geom name="ToiletPaperHanger_0_g1" type="cylinder" group="1" size="0.008 0.07" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="ToiletPaper_0" pos="2.0578 0 0.7" quat="1 0 0 0">
      <geom name="ToiletPaper_0_g0" type="cylinder" group="1" size="0.055 0.05" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="ToiletPaper_0_g1" type="cylinder" group="1" size="0.02 0.051" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.6 0.5 0.38 1"/>
    </body>
    <body name="HandTowelHolder_0" pos="0.7194 2.5 1.1852" quat="0 0 0 -1">
      <geom name="HandTowelHolder_0_g0" type="box" group="1" size="0.012 0.04 0.02" pos="-0.12 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="HandTowelHolder_0_g1" type="box" group="1" size="0.012 0.04 0.02" pos="0.12 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="HandTowelHolder_0_g2" type="cylinder" group="1" size="0.01 0.12" pos="0 0.075 0.02" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="HandTowel_0" pos="0.7194 2.5 1.2152" quat="0 0 0 -1">
      <geom name="HandTowel_0_g0" type="box" group="1" size="0.1 0.008 0.16" pos="0 0.06 -0.13" rgba="0.332 0.34 0.623 1"/>
      <geom name="HandTowel_0_g1" type="box" group="1" size="0.1 0.008 0.112" pos="0 0.09 -0.082" rgba="0.332 0.34 0.623 1"/>
    </body>
    <body name="Shelf_0" pos="0.4697 2.5 1.3359" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.686 0.476 0.347 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="2.75 1.175 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.615 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.565 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.655 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.42 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="SoapBar_0" pos="0.3955 2.4172 1.3657" quat="0.62196 0.00021 0.00012 -0.78305">
      <geom name="SoapBar_0_g0" type="ellipsoid" group="1" size="0.045 0.03 0.016" pos="0 0 0.016" rgba="0.925 0.957 0.949 1"/>
    </body>
    <body name="SprayBottle_0" pos="2.5084 0.1271 0.73" quat="0.18118 6e-05 -4e-05 0.98345">
      <geom name="SprayBottle_0_g0" type="cylinder" group="1" size="0.038 0.09" pos="0 0 0.09" rgba="0.189 0.588 0.827 1"/>
      <geom name="SprayBottle_0_g1" type="cylinder" group="1" size="0.015 0.025" pos="0 0 0.205" rgba="0.93 0.93 0.91 1"/>
      <geom name="SprayBottle_0_g2" type="box" group="1" size="0.018 0.04 0.02" pos="0 0.015 0.245" rgba="0.855 0.163 0.182 1"/>
    </body>
    <body name="Candle_0" pos="0.2527 2.4683 1.3659" quat="0.16904 -2e-05 -9e-05 -0.98561">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.863 0.793 0.512 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Cup_0" pos="2.6168 0.1321 0.73" quat="0.73489 -5e-05 -7e-05 0.67819">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.602 0.284 0.669 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
  </worldbody>
</mujoco>
