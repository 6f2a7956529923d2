<mujoco model="bathroom_val_02">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.8 0.8 0.78" rgb2="0.7 0.7 0.68" width="64" height="64"/>
    <material name="floor" texture="floor" texrepeat="2 2" texuniform="true"/>
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bottle" file="bottle.obj"/>
    <mesh name="toilet_bowl" file="toilet_bowl.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="0.75 0.675 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="1.75 1.575 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.4 1.275 0.05" material="floor" pos="1.25 1.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.4 1.275 0.05" material="wall" pos="1.25 1.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.35 0.05 1.25" material="wall" pos="1.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.225 0.05 1.25" material="wall" pos="2.55 1.125 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.38 0.05 1.25" material="wall" pos="2.22 2.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.39 2.3 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.39 2.28 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="1.06 2.235 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.52 0.05 1.25" material="wall" pos="0.42 2.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.225 0.05 1.25" material="wall" pos="-0.05 1.125 1.25" euler="0 0 -1.5708"/>
    <body name="ShowerGlass_0" pos="2.04 0.45 0" quat="0.70711 0 0 0.70711">
      <geom name="ShowerGlass_0_g0" type="box" group="1" size="0.45 0.45 0.04" pos="0 0 0.04" rgba="0.93 0.93 0.91 1"/>
      <geom name="ShowerGlass_0_g1" type="box" group="1" size="0.005 0.45 0.95" pos="0.445 0 1" rgba="0.75 0.85 0.9 0.35"/>
      <geom name="ShowerGlass_0_g2" type="box" group="1" size="0.45 0.005 0.95" pos="0 0.445 1" rgba="0.75 0.85 0.9 0.35"/>
      <geom name="ShowerGlass_0_g3" type="cylinder" group="1" size="0.06 0.01" pos="0 -0.33 1.9" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Toilet_0" pos="1.3546 0.37 0" quat="1 0 0 0">
      <geom name="Toilet_0_g0" type="mesh" group="1" pos="0 0.08 0" mesh="toilet_bowl" rgba="0.915 0.944 0.915 1"/>
      <geom name="Toilet_0_g1" type="ellipsoid" group="1" size="0.2 0.25 0.018" pos="0 0.08 0.41" rgba="0.915 0.944 0.915 1"/>
      <geom name="Toilet_0_g2" type="box" group="1" size="0.2 0.1 0.2" pos="0 -0.25 0.5" rgba="0.915 0.944 0.915 1"/>
      <geom name="Toilet_0_g3" type="box" group="1" size="0.21 0.11 0.015" pos="0 -0.25 0.715" rgba="0.915 0.944 0.915 1"/>
    </body>
    <body name="Sink_0" pos="0.26 0.5893 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sink_0_g0" type="box" group="1" size="0.39 0.22 0.395" pos="0 -0.03 0.415" rgba="0.451 0.246 0.191 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.4 0.25 0.02" pos="0 0 0.83" rgba="0.634 0.61 0.538 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.851" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.18 0.95" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.13 1.04" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mirror_0" pos="0 0.5893 1.25" quat="0.70711 0 0 -0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.4 0.012 0.36304" pos="0 0.012 0.36304" rgba="0.545 0.395 0.208 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.37 0.003 0.33304" pos="0 0.026 0.36304" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="TowelHolder_0" pos="0.362 0 1.2628" quat="1 0 0 0">
      <geom name="TowelHolder_0_g0" type="box" group="1" size="0.012 0.04 0.02" pos="-0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g1" type="box" group="1" size="0.012 0.04 0.02" pos="0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g2" type="cylinder" group="1" size="0.01 0.3" pos="0 0.075 0.02" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Towel_0" pos="0.362 0 1.2928" quat="1 0 0 0">
      <geom name="Towel_0_g0" type="box" group="1" size="0.26 0.008 0.32" pos="0 0.06 -0.29" rgba="0.293 0.458 0.595 1"/>
      <geom name="Towel_0_g1" type="box" group="1" size="0.26 0.008 0.224" pos="0 0.09 -0.194" rgba="0.293 0.458 0.595 1"/>
    </body>
    <body name="ToiletPaperHanger_0" pos="1.8046 0 0.7" quat="1 0 0 0">
      <geom name="ToiletPaperHanger_0_g0" type="box" group="1" size="0.02 0.02 0.03" pos="-0.075 0.02 0.03" rgba="0.68 0.7 0.73 1"/>
      <geom name="ToiletPaperHanger_0_g1" type="cylinder" group="1" size="0.008 0.07" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="ToiletPaper_0" pos="1.8046 0 0.7" quat="1 0 0 0">
      <geom name="ToiletPaper_0_g0" type="cylinder" group="1" size="0.055 0.05" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="ToiletPaper_0_g1" type="cylinder" group="1" size="0.02 0.051" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.6 0.5 0.38 1"/>
    </body>
    <body name="Shelf_0" pos="1.6312 0 1.2432" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.431 0.252 0.207 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="2.5 1.38 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.36 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.31 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.4 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0.74 2.25 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="SoapBar_0" pos="0.1892 0.8946 0.8498" quat="0.80978 0.00014 -6e-05 -0.58673">
      <geom name="SoapBar_0_g0" type="ellipsoid" group="1" size="0.045 0.03 0.016" pos="0 0 0.016" rgba="0.797 0.91 0.956 1"/>
    </body>
    <body name="SprayBottle_0" pos="1.2887 0.1337 0.73" quat="0.68344 -2e-05 -0.0001 0.73001">
      <geom name="SprayBottle_0_g0" type="cylinder" group="1" size="0.038 0.09" pos="0 0 0.09" rgba="0.193 0.565 0.842 1"/>
      <geom name="SprayBottle_0_g1" type="cylinder" group="1" size="0.015 0.025" pos="0 0 0.205" rgba="0.93 0.93 0.91 1"/>
      <geom name="SprayBottle_0_g2" type="box" group="1" size="0.018 0.04 0.02" pos="0 0.015 0.245" rgba="0.629 0.3 0.728 1"/>
    </body>
    <body name="Candle_0" pos="0.2175 0.3104 0.85" quat="0.01856 0 0 -0.99983">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.923 0.797 0.466 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="ScrubBrush_0" pos="1.4967 0.0749 1.2732" quat="0.99999 8e-05 -1e-05 0.0054">
      <geom name="ScrubBrush_0_g0" type="cylinder" group="1" size="0.06 0.06" pos="0 0 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="ScrubBrush_0_g1" type="cylinder" group="1" size="0.012 0.12" pos="0 0 0.22" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Bottle_0" pos="0.3825 0.2865 0.85" quat="0.96906 0.00018 -0.00022 -0.24683">
      <geom name="Bottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bottle" rgba="0.925 0.918 0.923 1"/>
      <geom name="Bottle_0_g1" type="cylinder" group="1" size="0.013 0.012" pos="0 0 0.25" rgba="0.83 0.19 0.197 1"/>
    </body>
  </worldbody>
</mujoco>
