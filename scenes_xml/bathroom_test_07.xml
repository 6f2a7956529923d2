<mujoco model="bathroom_test_07">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.62 0.55 0.45" rgb2="0.57 0.5 0.41" width="64" height="64"/>
    <material name="floor" texture="floor" texrepeat="2 2" texuniform="true"/>
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bottle" file="bottle.obj"/>
    <mesh name="toilet_bowl" file="toilet_bowl.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="0.9 0.6 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.1 1.4 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.65 1.15 0.05" material="floor" pos="1.5 1 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.65 1.15 0.05" material="wall" pos="1.5 1 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.6 0.05 1.25" material="wall" pos="1.5 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.1 0.05 1.25" material="wall" pos="3.05 1 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.6 0.05 1.25" material="wall" pos="1.5 2.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.425 0.05 1.25" material="wall" pos="-0.05 1.675 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 0.8 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 0.8 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 0.47 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.225 0.05 1.25" material="wall" pos="-0.05 0.125 1.25" euler="0 0 -1.5708"/>
    <body name="ShowerGlass_0" pos="2.54 0.45 0" quat="0.70711 0 0 0.70711">
      <geom name="ShowerGlass_0_g0" type="box" group="1" size="0.45 0.45 0.04" pos="0 0 0.04" rgba="0.93 0.93 0.91 1"/>
      <geom name="ShowerGlass_0_g1" type="box" group="1" size="0.005 0.45 0.95" pos="0.445 0 1" rgba="0.75 0.85 0.9 0.35"/>
      <geom name="ShowerGlass_0_g2" type="box" group="1" size="0.45 0.005 0.95" pos="0 0.445 1" rgba="0.75 0.85 0.9 0.35"/>
      <geom name="ShowerGlass_0_g3" type="cylinder" group="1" size="0.06 0.01" pos="0 -0.33 1.9" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Toilet_0" pos="2.2434 1.63 0" quat="0 0 0 -1">
      <geom name="Toilet_0_g0" type="mesh" group="1" pos="0 0.08 0" mesh="toilet_bowl" rgba="0.914 0.934 0.897 1"/>
      <geom name="Toilet_0_g1" type="ellipsoid" group="1" size="0.2 0.25 0.018" pos="0 0.08 0.41" rgba="0.914 0.934 0.897 1"/>
      <geom name="Toilet_0_g2" type="box" group="1" size="0.2 0.1 0.2" pos="0 -0.25 0.5" rgba="0.914 0.934 0.897 1"/>
      <geom name="Toilet_0_g3" type="box" group="1" size="0.21 0.11 0.015" pos="0 -0.25 0.715" rgba="0.914 0.934 0.897 1"/>
    </body>
    <body name="Sink_0" pos="1.4838 0.26 0" quat="1 0 0 0">
      <geom name="Sink_0_g0" type="box" group="1" size="0.39 0.22 0.395" pos="0 -0.03 0.415" rgba="0.765 0.631 0.477 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.4 0.25 0.02" pos="0 0 0.83" rgba="0.59 0.556 0.523 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.851" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.18 0.95" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.13 1.04" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mirror_0" pos="1.4838 0 1.25" quat="1 0 0 0">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.4 0.012 0.30347" pos="0 0.012 0.30347" rgba="0.52 0.348 0.229 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.37 0.003 0.27347" pos="0 0.026 0.30347" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="TowelHolder_0" pos="2.3483 0 1.2112" quat="1 0 0 0">
      <geom name="TowelHolder_0_g0" type="box" group="1" size="0.012 0.04 0.02" pos="-0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g1" type="box" group="1" size="0.012 0.04 0.02" pos="0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g2" type="cylinder" group="1" size="0.01 0.3" pos="0 0.075 0.02" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Towel_0" pos="2.3483 0 1.2412" quat="1 0 0 0">
      <geom name="Towel_0_g0" type="box" group="1" size="0.26 0.008 0.32" pos="0 0.06 -0.29" rgba="0.346 0.398 0.546 1"/>
      <geom name="Towel_0_g1" type="box" group="1" size="0.26 0.008 0.224" pos="0 0.09 -0.194" rgba="0.346 0.398 0.546 1"/>
    </body>
    <body name="ToiletPaperHanger_0" pos="1.7934 2 0.7" quat="0 0 0 -1">
      <geom name="ToiletPaperHanger_0_g0" type="box" group="1" size="0.02 0.02 0.03" pos="-0.075 0.02 0.03" rgba="0.68 0.7 0.73 1"/>
      <geom name="ToiletPaperHanger_0_g1" type="cylinder" group="1" size="0.008 0.07" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="ToiletPaper_0" pos="1.7934 2 0.7" quat="0 0 0 -1">
      <geom name="ToiletPaper_0_g0" type="cylinder" group="1" size="0.055 0.05" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="ToiletPaper_0_g1" type="cylinder" group="1" size="0.02 0.051" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.6 0.5 0.38 1"/>
    </body>
    <body name="Shelf_0" pos="1.3614 0 1.2176" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.814 0.631 0.489 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.3 2 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.54 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.49 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.58 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.15 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="SoapBar_0" pos="1.7829 0.3203 0.8497" quat="0.9989 -8e-05 -7e-05 -0.04697">
      <geom name="SoapBar_0_g0" type="ellipsoid" group="1" size="0.045 0.03 0.016" pos="0 0 0.016" rgba="0.819 0.93 0.932 1"/>
    </body>
    <body name="SprayBottle_0" pos="2.1679 1.8877 0.7297" quat="0.21054 -6e-05 1e-05 -0.97759">
      <geom name="SprayBottle_0_g0" type="cylinder" group="1" size="0.038 0.09" pos="0 0 0.09" rgba="0.191 0.526 0.886 1"/>
      <geom name="SprayBottle_0_g1" type="cylinder" group="1" size="0.015 0.025" pos="0 0 0.205" rgba="0.93 0.93 0.91 1"/>
      <geom name="SprayBottle_0_g2" type="box" group="1" size="0.018 0.04 0.02" pos="0 0.015 0.245" rgba="0.282 0.66 0.376 1"/>
    </body>
    <body name="DishSponge_0" pos="1.7934 0.0901 0.8497" quat="0.16822 0 0 0.98575">
      <geom name="DishSponge_0_g0" type="box" group="1" size="0.05 0.035 0.012" pos="0 0 0.012" rgba="0.95 0.85 0.25 1"/>
      <geom name="DishSponge_0_g1" type="box" group="1" size="0.05 0.035 0.005" pos="0 0 0.029" rgba="0.25 0.55 0.3 1"/>
    </body>
    <body name="Cup_0" pos="1.1663 0.4278 0.8497" quat="0.5235 0 0 0.85203">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.937 0.499 0.134 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Bottle_0" pos="2.3401 1.8747 0.7297" quat="0.24523 -6e-05 -0.00015 -0.96947">
      <geom name="Bottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bottle" rgba="0.964 0.967 0.92 1"/>
      <geom name="Bottle_0_g1" type="cylinder" group="1" size="0.013 0.012" pos="0 0 0.25" rgba="0.91 0.521 0.119 1"/>
    </body>
    <body name="SoapBar_1" pos="1.1784 0.303 0.8497" quat="0.94787 -1e-05 -2e-05 0.31867">
      <geom name="SoapBar_1_g0" type="ellipsoid" group="1" size="0.045 0.03 0.016" pos="0 0 0.016" rgba="0.818 0.937 0.911 1"/>
    </body>
    <body name="SprayBottle_1" pos="1.1664 0.1778 0.8497" quat="0.53639 2e-05 2e-05 -0.84397">
      <geom name="SprayBottle_1_g0" type="cylinder" group="1" size="0.038 0.09" pos="0 0 0.09" rgba="0.31 0.682 0.318 1"/>
      <geom name="SprayBottle_1_g1" type="cylinder" group="1" size="0.015 0.025" pos="0 0 0.205" rgba="0.93 0.93 0.91 1"/>
      <geom name="SprayBottle_1_g2" type="box" group="1" size="0.018 0.04 0.02" pos="0 0.015 0.245" rgba="0.195 0.525 0.878 1"/>
    </body>
  </worldbody>
</mujoco>
