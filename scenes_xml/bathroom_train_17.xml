<mujoco model="bathroom_train_17">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.62 0.55 0.45 1"/>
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
    <geom name="shell_wall1_0" type="box" size="1.35 0.05 1.25" material="wall" pos="3.05 1.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.915 0.05 1.25" material="wall" pos="2.185 2.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="0.82 2.55 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="0.82 2.53 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="0.49 2.485 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.235 0.05 1.25" material="wall" pos="0.135 2.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.35 0.05 1.25" material="wall" pos="-0.05 1.25 1.25" euler="0 0 -1.5708"/>
    <body name="Bathtub_0" pos="2.62 0.7735 0" quat="0.70711 0 0 0.70711">
      <geom name="Bathtub_0_g0" type="box" group="1" size="0.7735 0.37 0.05" pos="0 0 0.05" rgba="0.916 0.949 0.93 1"/>
      <geom name="Bathtub_0_g1" type="box" group="1" size="0.7735 0.03 0.275" pos="0 -0.34 0.275" rgba="0.916 0.949 0.93 1"/>
      <geom name="Bathtub_0_g2" type="box" group="1" size="0.7735 0.03 0.275" pos="0 0.34 0.275" rgba="0.916 0.949 0.93 1"/>
      <geom name="Bathtub_0_g3" type="box" group="1" size="0.03 0.37 0.275" pos="-0.7435 0 0.275" rgba="0.916 0.949 0.93 1"/>
      <geom name="Bathtub_0_g4" type="box" group="1" size="0.03 0.37 0.275" pos="0.7435 0 0.275" rgba="0.916 0.949 0.93 1"/>
      <geom name="Bathtub_0_g5" type="box" group="1" size="0.7135 0.31 0.003" pos="0 0 0.1" rgba="0.6 0.72 0.8 1"/>
    </body>
    <body name="Toilet_0" pos="1.0637 0.37 0" quat="1 0 0 0">
      <geom name="Toilet_0_g0" type="mesh" group="1" pos="0 0.08 0" mesh="toilet_bowl" rgba="0.936 0.935 0.89 1"/>
      <geom name="Toilet_0_g1" type="ellipsoid" group="1" size="0.2 0.25 0.018" pos="0 0.08 0.41" rgba="0.936 0.935 0.89 1"/>
      <geom name="Toilet_0_g2" type="box" group="1" size="0.2 0.1 0.2" pos="0 -0.25 0.5" rgba="0.936 0.935 0.89 1"/>
      <geom name="Toilet_0_g3" type="box" group="1" size="0.21 0.11 0.015" pos="0 -0.25 0.715" rgba="0.936 0.935 0.89 1"/>
    </body>
    <body name="Sink_0" pos="0.26 1.0255 0" quat="0.70711 0 0 -0.70711">
      <geom name="Sink_0_g0" type="box" group="1" size="0.34 0.22 0.395" pos="0 -0.03 0.415" rgba="0.766 0.674 0.465 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.35 0.25 0.02" pos="0 0 0.83" rgba="0.601 0.568 0.517 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.851" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.18 0.95" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.13 1.04" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mirror_0" pos="0 1.0255 1.25" quat="0.70711 0 0 -0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.35 0.012 0.37388" pos="0 0.012 0.37388" rgba="0.938 0.919 0.904 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.32 0.003 0.34388" pos="0 0.026 0.37388" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="TowelHolder_0" pos="0 1.9414 1.2767" quat="0.70711 0 0 -0.70711">
      <geom name="TowelHolder_0_g0" type="box" group="1" size="0.012 0.04 0.02" pos="-0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g1" type="box" group="1" size="0.012 0.04 0.02" pos="0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g2" type="cylinder" group="1" size="0.01 0.3" pos="0 0.075 0.02" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Towel_0" pos="0 1.9414 1.3067" quat="0.70711 0 0 -0.70711">
      <geom name="Towel_0_g0" type="box" group="1" size="0.26 0.008 0.32" pos="0 0.06 -0.29" rgba="0.775 0.661 0.528 1"/>
      <geom name="Towel_0_g1" type="box" group="1" size="0.26 0.008 0.224" pos="0 0.09 -0.194" rgba="0.775 0.661 0.528 1"/>
    </body>
    <body name="ToiletPaperHanger_0" pos="1.5137 0 0.7" quat="1 0 0 0">
      <geom name="ToiletPaperHanger_0_g0" type="box" group="1" size="0.02 0.02 0.03" pos="-0.075 0.02 0.03" rgba="0.68 0.7 0.73 1"/>
      <geom name="ToiletPaperHanger_0_g1" type="cylinder" group="1" size="0.008 0.07" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="ToiletPaper_0" pos="1.5137 0 0.7" quat="1 0 0 0">
      <geom name="ToiletPaper_0_g0" type="cylinder" group="1" size="0.055 0.05" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="ToiletPaper_0_g1" type="cylinder" group="1" size="0.02 0.051" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.6 0.5 0.38 1"/>
    </body>
    <body name="Shelf_0" pos="3 1.9851 1.3028" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.662 0.465 0.297 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.2992 0.17 0" quat="1 0 0 0">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.215 0.19 0.23 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.87 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.67 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.62 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.71 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0.17 2.5 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="SoapBar_0" pos="0.2599 1.3013 0.8498" quat="0.02982 3e-05 -2e-05 0.99956">
      <geom name="SoapBar_0_g0" type="ellipsoid" group="1" size="0.045 0.03 0.016" pos="0 0 0.016" rgba="0.921 0.957 0.911 1"/>
    </body>
    <body name="SprayBottle_0" pos="2.9617 2.0975 1.3328" quat="0.15037 -8e-05 2e-05 -0.98863">
      <geom name="SprayBottle_0_g0" type="cylinder" group="1" size="0.038 0.09" pos="0 0 0.09" rgba="0.915 0.968 0.888 1"/>
      <geom name="SprayBottle_0_g1" type="cylinder" group="1" size="0.015 0.025" pos="0 0 0.205" rgba="0.93 0.93 0.91 1"/>
      <geom name="SprayBottle_0_g2" type="box" group="1" size="0.018 0.04 0.02" pos="0 0.015 0.245" rgba="0.854 0.197 0.197 1"/>
    </body>
    <body name="SoapBottle_0" pos="0.1036 0.7558 0.85" quat="0.99831 -1e-05 0 -0.05803">
      <geom name="SoapBottle_0_g0" type="box" group="1" size="0.04 0.025 0.07" pos="0 0 0.07" rgba="0.285 0.715 0.337 1"/>
      <geom name="SoapBottle_0_g1" type="cylinder" group="1" size="0.01 0.02" pos="0 0 0.16" rgba="0.93 0.93 0.91 1"/>
      <geom name="SoapBottle_0_g2" type="box" group="1" size="0.025 0.008 0.006" pos="0 0.01 0.18" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
