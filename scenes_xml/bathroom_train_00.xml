<mujoco model="bathroom_train_00">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.9 0.88 0.84" rgb2="0.35 0.35 0.37" width="64" height="64"/>
    <material name="floor" texture="floor" texrepeat="2 2" texuniform="true"/>
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bottle" file="bottle.obj"/>
    <mesh name="toilet_bowl" file="toilet_bowl.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="0.75 0.825 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="1.75 1.925 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.4 1.525 0.05" material="floor" pos="1.25 1.375 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.4 1.525 0.05" material="wall" pos="1.25 1.375 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.35 0.05 1.25" material="wall" pos="1.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.475 0.05 1.25" material="wall" pos="2.55 1.375 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.68 0.05 1.25" material="wall" pos="1.92 2.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="0.79 2.8 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="0.79 2.78 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="0.46 2.735 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.22 0.05 1.25" material="wall" pos="0.12 2.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.475 0.05 1.25" material="wall" pos="-0.05 1.375 1.25" euler="0 0 -1.5708"/>
    <body name="Bathtub_0" pos="0.38 0.947 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bathtub_0_g0" type="box" group="1" size="0.80298 0.37 0.05" pos="0 0 0.05" rgba="0.924 0.932 0.894 1"/>
      <geom name="Bathtub_0_g1" type="box" group="1" size="0.80298 0.03 0.275" pos="0 -0.34 0.275" rgba="0.924 0.932 0.894 1"/>
      <geom name="Bathtub_0_g2" type="box" group="1" size="0.80298 0.03 0.275" pos="0 0.34 0.275" rgba="0.924 0.932 0.894 1"/>
      <geom name="Bathtub_0_g3" type="box" group="1" size="0.03 0.37 0.275" pos="-0.77298 0 0.275" rgba="0.924 0.932 0.894 1"/>
      <geom name="Bathtub_0_g4" type="box" group="1" size="0.03 0.37 0.275" pos="0.77298 0 0.275" rgba="0.924 0.932 0.894 1"/>
      <geom name="Bathtub_0_g5" type="box" group="1" size="0.74298 0.31 0.003" pos="0 0 0.1" rgba="0.6 0.72 0.8 1"/>
    </body>
    <body name="Toilet_0" pos="1.8046 0.37 0" quat="1 0 0 0">
      <geom name="Toilet_0_g0" type="mesh" group="1" pos="0 0.08 0" mesh="toilet_bowl" rgba="0.936 0.942 0.893 1"/>
      <geom name="Toilet_0_g1" type="ellipsoid" group="1" size="0.2 0.25 0.018" pos="0 0.08 0.41" rgba="0.936 0.942 0.893 1"/>
      <geom name="Toilet_0_g2" type="box" group="1" size="0.2 0.1 0.2" pos="0 -0.25 0.5" rgba="0.936 0.942 0.893 1"/>
      <geom name="Toilet_0_g3" type="box" group="1" size="0.21 0.11 0.015" pos="0 -0.25 0.715" rgba="0.936 0.942 0.893 1"/>
    </body>
    <body name="Sink_0" pos="1.742 2.49 0" quat="0 0 0 -1">
      <geom name="Sink_0_g0" type="box" group="1" size="0.34 0.22 0.395" pos="0 -0.03 0.415" rgba="0.637 0.54 0.337 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.35 0.25 0.02" pos="0 0 0.83" rgba="0.949 0.949 0.958 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.851" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.18 0.95" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.13 1.04" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mirror_0" pos="1.742 2.75 1.25" quat="0 0 0 -1">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.35 0.012 0.34436" pos="0 0.012 0.34436" rgba="0.701 0.663 0.691 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.32 0.003 0.31436" pos="0 0.026 0.34436" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="TowelHolder_0" pos="2.5 1.4407 1.2288" quat="0.70711 0 0 0.70711">
      <geom name="TowelHolder_0_g0" type="box" group="1" size="0.012 0.04 0.02" pos="-0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g1" type="box" group="1" size="0.012 0.04 0.02" pos="0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g2" type="cylinder" group="1" size="0.01 0.3" pos="0 0.075 0.02" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Towel_0" pos="2.5 1.4407 1.2588" quat="0.70711 0 0 0.70711">
      <geom name="Towel_0_g0" type="box" group="1" size="0.26 0.008 0.32" pos="0 0.06 -0.29" rgba="0.881 0.964 0.894 1"/>
      <geom name="Towel_0_g1" type="box" group="1" size="0.26 0.008 0.224" pos="0 0.09 -0.194" rgba="0.881 0.964 0.894 1"/>
    </body>
    <body name="ToiletPaperHanger_0" pos="2.2546 0 0.7" quat="1 0 0 0">
      <geom name="ToiletPaperHanger_0_g0" type="box" group="1" size="0.02 0.02 0.03" pos="-0.075 0.02 0.03" rgba="0.68 0.7 0.73 1"/>
      <geom name="ToiletPaperHanger_0_g1" type="cylinder" group="1" size="0.008 0.07" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="ToiletPaper_0" pos="2.2546 0 0.7" quat="1 0 0 0">
      <geom name="ToiletPaper_0_g0" type="cylinder" group="1" size="0.055 0.05" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="ToiletPaper_0_g1" type="cylinder" group="1" size="0.02 0.051" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.6 0.5 0.38 1"/>
    </body>
    <body name="Shelf_0" pos="0 1.6985 1.3387" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.408 0.288 0.137 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.24 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.53 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.48 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.57 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0.14 2.75 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="SoapBar_0" pos="2.0296 2.4599 0.8498" quat="0.72137 -2e-05 -1e-05 0.69255">
      <geom name="SoapBar_0_g0" type="ellipsoid" group="1" size="0.045 0.03 0.016" pos="0 0 0.016" rgba="0.926 0.913 0.936 1"/>
    </body>
    <body name="SprayBottle_0" pos="0.038 1.917 1.3687" quat="0.54486 -2e-05 -2e-05 -0.83853">
      <geom name="SprayBottle_0_g0" type="cylinder" group="1" size="0.038 0.09" pos="0 0 0.09" rgba="0.92 0.965 0.873 1"/>
      <geom name="SprayBottle_0_g1" type="cylinder" group="1" size="0.015 0.025" pos="0 0 0.205" rgba="0.93 0.93 0.91 1"/>
      <geom name="SprayBottle_0_g2" type="box" group="1" size="0.018 0.04 0.02" pos="0 0.015 0.245" rgba="0.324 0.702 0.348 1"/>
    </body>
    <body name="Bottle_0" pos="0.0555 1.8024 1.3687" quat="0.76594 6e-05 -0.00027 -0.64291">
      <geom name="Bottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bottle" rgba="0.302 0.609 0.363 1"/>
      <geom name="Bottle_0_g1" type="cylinder" group="1" size="0.013 0.012" pos="0 0 0.25" rgba="0.874 0.205 0.235 1"/>
    </body>
    <body name="DishSponge_0" pos="1.8834 0.1238 0.73" quat="0.71381 0 0 0.70034">
      <geom name="DishSponge_0_g0" type="box" group="1" size="0.05 0.035 0.012" pos="0 0 0.012" rgba="0.95 0.85 0.25 1"/>
      <geom name="DishSponge_0_g1" type="box" group="1" size="0.05 0.035 0.005" pos="0 0 0.029" rgba="0.25 0.55 0.3 1"/>
    </body>
    <body name="Candle_0" pos="1.7649 0.1126 0.73" quat="0.92562 0 0 -0.37846">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.766 0.194 0.188 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Watch_0" pos="0.0396 1.0016 0.55" quat="0.02555 0 0 0.99967">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.429 0.325 0.236 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
