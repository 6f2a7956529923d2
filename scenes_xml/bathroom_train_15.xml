<mujoco model="bathroom_train_15">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.42 0.3 0.22 1"/>
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="toilet_bowl" file="toilet_bowl.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="0.825 0.6 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="1.925 1.4 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.525 1.15 0.05" material="floor" pos="1.375 1 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.525 1.15 0.05" material="wall" pos="1.375 1 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.475 0.05 1.25" material="wall" pos="1.375 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.405 0.05 1.25" material="wall" pos="2.8 0.305 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.8 1.16 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.78 1.16 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="2.735 1.49 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.245 0.05 1.25" material="wall" pos="2.8 1.855 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.475 0.05 1.25" material="wall" pos="1.375 2.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.1 0.05 1.25" material="wall" pos="-0.05 1 1.25" euler="0 0 -1.5708"/>
    <body name="Bathtub_0" pos="0.38 1.1597 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bathtub_0_g0" type="box" group="1" size="0.79032 0.37 0.05" pos="0 0 0.05" rgba="0.943 0.913 0.905 1"/>
      <geom name="Bathtub_0_g1" type="box" group="1" size="0.79032 0.03 0.275" pos="0 -0.34 0.275" rgba="0.943 0.913 0.905 1"/>
      <geom name="Bathtub_0_g2" type="box" group="1" size="0.79032 0.03 0.275" pos="0 0.34 0.275" rgba="0.943 0.913 0.905 1"/>
      <geom name="Bathtub_0_g3" type="box" group="1" size="0.03 0.37 0.275" pos="-0.76032 0 0.275" rgba="0.943 0.913 0.905 1"/>
      <geom name="Bathtub_0_g4" type="box" group="1" size="0.03 0.37 0.275" pos="0.76032 0 0.275" rgba="0.943 0.913 0.905 1"/>
      <geom name="Bathtub_0_g5" type="box" group="1" size="0.73032 0.31 0.003" pos="0 0 0.1" rgba="0.6 0.72 0.8 1"/>
    </body>
    <body name="Toilet_0" pos="1.039 1.63 0" quat="0 0 0 -1">
      <geom name="Toilet_0_g0" type="mesh" group="1" pos="0 0.08 0" mesh="toilet_bowl" rgba="0.945 0.938 0.907 1"/>
      <geom name="Toilet_0_g1" type="ellipsoid" group="1" size="0.2 0.25 0.018" pos="0 0.08 0.41" rgba="0.945 0.938 0.907 1"/>
      <geom name="Toilet_0_g2" type="box" group="1" size="0.2 0.1 0.2" pos="0 -0.25 0.5" rgba="0.945 0.938 0.907 1"/>
      <geom name="Toilet_0_g3" type="box" group="1" size="0.21 0.11 0.015" pos="0 -0.25 0.715" rgba="0.945 0.938 0.907 1"/>
    </body>
    <body name="Sink_0" pos="1.3584 0.26 0" quat="1 0 0 0">
      <geom name="Sink_0_g0" type="box" group="1" size="0.29 0.22 0.395" pos="0 -0.03 0.415" rgba="0.66 0.501 0.331 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.3 0.25 0.02" pos="0 0 0.83" rgba="0.865 0.855 0.793 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.18 0.16 0.004" pos="0 0.02 0.851" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.18 0.95" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.13 1.04" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mirror_0" pos="1.3584 0 1.25" quat="1 0 0 0">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.32208" pos="0 0.012 0.32208" rgba="0.685 0.663 0.755 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.29208" pos="0 0.026 0.32208" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="TowelHolder_0" pos="0 1.3037 1.2417" quat="0.70711 0 0 -0.70711">
      <geom name="TowelHolder_0_g0" type="box" group="1" size="0.012 0.04 0.02" pos="-0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g1" type="box" group="1" size="0.012 0.04 0.02" pos="0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g2" type="cylinder" group="1" size="0.01 0.3" pos="0 0.075 0.02" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Towel_0" pos="0 1.3037 1.2717" quat="0.70711 0 0 -0.70711">
      <geom name="Towel_0_g0" type="box" group="1" size="0.26 0.008 0.32" pos="0 0.06 -0.29" rgba="0.608 0.246 0.238 1"/>
      <geom name="Towel_0_g1" type="box" group="1" size="0.26 0.008 0.224" pos="0 0.09 -0.194" rgba="0.608 0.246 0.238 1"/>
    </body>
    <body name="ToiletPaperHanger_0" pos="0.589 2 0.7" quat="0 0 0 -1">
      <geom name="ToiletPaperHanger_0_g0" type="box" group="1" size="0.02 0.02 0.03" pos="-0.075 0.02 0.03" rgba="0.68 0.7 0.73 1"/>
      <geom name="ToiletPaperHanger_0_g1" type="cylinder" group="1" size="0.008 0.07" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="ToiletPaper_0" pos="0.589 2 0.7" quat="0 0 0 -1">
      <geom name="ToiletPaper_0_g0" type="cylinder" group="1" size="0.055 0.05" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="ToiletPaper_0_g1" type="cylinder" group="1" size="0.02 0.051" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.6 0.5 0.38 1"/>
    </body>
    <body name="Shelf_0" pos="0 1.1979 1.1423" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.436 0.311 0.174 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.115 2 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.625 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.575 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.665 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="2.75 1.81 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="SoapBar_0" pos="0.0159 1.4456 1.1829" quat="0.58271 0.26093 0.21313 0.73955">
      <geom name="SoapBar_0_g0" type="ellipsoid" group="1" size="0.045 0.03 0.016" pos="0 0 0.016" rgba="0.945 0.869 0.571 1"/>
    </body>
    <body name="SprayBottle_0" pos="0.024 1.1715 1.1732" quat="0.99716 -9e-05 0.01288 0.0742">
      <geom name="SprayBottle_0_g0" type="cylinder" group="1" size="0.038 0.09" pos="0 0 0.09" rgba="0.171 0.563 0.885 1"/>
      <geom name="SprayBottle_0_g1" type="cylinder" group="1" size="0.015 0.025" pos="0 0 0.205" rgba="0.93 0.93 0.91 1"/>
      <geom name="SprayBottle_0_g2" type="box" group="1" size="0.018 0.04 0.02" pos="0 0.015 0.245" rgba="0.34 0.71 0.365 1"/>
    </body>
    <body name="Cup_0" pos="1.1077 1.8884 0.73" quat="0.19138 0 0 -0.98152">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.595 0.293 0.732 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="DishSponge_0" pos="1.002 1.8803 0.73" quat="0.74408 0 0 -0.66809">
      <geom name="DishSponge_0_g0" type="box" group="1" size="0.05 0.035 0.012" pos="0 0 0.012" rgba="0.95 0.85 0.25 1"/>
      <geom name="DishSponge_0_g1" type="box" group="1" size="0.05 0.035 0.005" pos="0 0 0.029" rgba="0.25 0.55 0.3 1"/>
    </body>
    <body name="SoapBottle_0" pos="0.0559 1.0713 1.2152" quat="0.65886 -0.21663 -0.34978 0.62978">
      <geom name="SoapBottle_0_g0" type="box" group="1" size="0.04 0.025 0.07" pos="0 0 0.07" rgba="0.967 0.72 0.188 1"/>
      <geom name="SoapBottle_0_g1" type="cylinder" group="1" size="0.01 0.02" pos="0 0 0.16" rgba="0.93 0.93 0.91 1"/>
      <geom name="SoapBottle_0_g2" type="box" group="1" size="0.025 0.008 0.006" pos="0 0.01 0.18" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
