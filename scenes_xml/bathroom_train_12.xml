<mujoco model="bathroom_train_12">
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
    <material name="wall" rgba="0.92 0.9 0.85 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="toilet_bowl" file="toilet_bowl.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="0.825 0.825 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="1.925 1.925 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.525 1.525 0.05" material="floor" pos="1.375 1.375 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.525 1.525 0.05" material="wall" pos="1.375 1.375 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.475 0.05 1.25" material="wall" pos="1.375 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.475 0.05 1.25" material="wall" pos="2.8 1.375 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.475 0.05 1.25" material="wall" pos="1.375 2.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.55 0.05 1.25" material="wall" pos="-0.05 2.3 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 1.3 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 1.3 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 0.97 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.475 0.05 1.25" material="wall" pos="-0.05 0.375 1.25" euler="0 0 -1.5708"/>
    <body name="Bathtub_0" pos="1.8869 2.37 0" quat="0 0 0 -1">
      <geom name="Bathtub_0_g0" type="box" group="1" size="0.81309 0.37 0.05" pos="0 0 0.05" rgba="0.93 0.943 0.923 1"/>
      <geom name="Bathtub_0_g1" type="box" group="1" size="0.81309 0.03 0.275" pos="0 -0.34 0.275" rgba="0.93 0.943 0.923 1"/>
      <geom name="Bathtub_0_g2" type="box" group="1" size="0.81309 0.03 0.275" pos="0 0.34 0.275" rgba="0.93 0.943 0.923 1"/>
      <geom name="Bathtub_0_g3" type="box" group="1" size="0.03 0.37 0.275" pos="-0.78309 0 0.275" rgba="0.93 0.943 0.923 1"/>
      <geom name="Bathtub_0_g4" type="box" group="1" size="0.03 0.37 0.275" pos="0.78309 0 0.275" rgba="0.93 0.943 0.923 1"/>
      <geom name="Bathtub_0_g5" type="box" group="1" size="0.75309 0.31 0.003" pos="0 0 0.1" rgba="0.6 0.72 0.8 1"/>
    </body>
    <body name="Toilet_0" pos="0.4772 2.38 0" quat="0 0 0 -1">
      <geom name="Toilet_0_g0" type="mesh" group="1" pos="0 0.08 0" mesh="toilet_bowl" rgba="0.941 0.916 0.891 1"/>
      <geom name="Toilet_0_g1" type="ellipsoid" group="1" size="0.2 0.25 0.018" pos="0 0.08 0.41" rgba="0.941 0.916 0.891 1"/>
      <geom name="Toilet_0_g2" type="box" group="1" size="0.2 0.1 0.2" pos="0 -0.25 0.5" rgba="0.941 0.916 0.891 1"/>
      <geom name="Toilet_0_g3" type="box" group="1" size="0.21 0.11 0.015" pos="0 -0.25 0.715" rgba="0.941 0.916 0.891 1"/>
    </body>
    <body name="Sink_0" pos="2.49 0.777 0" quat="0.70711 0 0 0.70711">
      <geom name="Sink_0_g0" type="box" group="1" size="0.39 0.22 0.395" pos="0 -0.03 0.415" rgba="0.688 0.489 0.335 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.4 0.25 0.02" pos="0 0 0.83" rgba="0.894 0.936 0.963 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.851" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.18 0.95" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.13 1.04" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mirror_0" pos="2.75 0.777 1.25" quat="0.70711 0 0 0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.4 0.012 0.36982" pos="0 0.012 0.36982" rgba="0.914 0.966 0.932 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.37 0.003 0.33982" pos="0 0.026 0.36982" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="TowelHolder_0" pos="2.75 0.4791 1.1643" quat="0.70711 0 0 0.70711">
      <geom name="TowelHolder_0_g0" type="box" group="1" size="0.012 0.04 0.02" pos="-0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g1" type="box" group="1" size="0.012 0.04 0.02" pos="0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g2" type="cylinder" group="1" size="0.01 0.3" pos="0 0.075 0.02" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Towel_0" pos="2.75 0.4791 1.1943" quat="0.70711 0 0 0.70711">
      <geom name="Towel_0_g0" type="box" group="1" size="0.26 0.008 0.32" pos="0 0.06 -0.29" rgba="0.969 0.915 0.901 1"/>
      <geom name="Towel_0_g1" type="box" group="1" size="0.26 0.008 0.224" pos="0 0.09 -0.194" rgba="0.969 0.915 0.901 1"/>
    </body>
    <body name="ToiletPaperHanger_0" pos="0.9272 2.75 0.7" quat="0 0 0 -1">
      <geom name="ToiletPaperHanger_0_g0" type="box" group="1" size="0.02 0.02 0.03" pos="-0.075 0.02 0.03" rgba="0.68 0.7 0.73 1"/>
      <geom name="ToiletPaperHanger_0_g1" type="cylinder" group="1" size="0.008 0.07" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="ToiletPaper_0" pos="0.9272 2.75 0.7" quat="0 0 0 -1">
      <geom name="ToiletPaper_0_g0" type="cylinder" group="1" size="0.055 0.05" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="ToiletPaper_0_g1" type="cylinder" group="1" size="0.02 0.051" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.6 0.5 0.38 1"/>
    </body>
    <body name="HandTowelHolder_0" pos="2.435 2.75 1.147" quat="0 0 0 -1">
      <geom name="HandTowelHolder_0_g0" type="box" group="1" size="0.012 0.04 0.02" pos="-0.12 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="HandTowelHolder_0_g1" type="box" group="1" size="0.012 0.04 0.02" pos="0.12 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="HandTowelHolder_0_g2" type="cylinder" group="1" size="0.01 0.12" pos="0 0.075 0.02" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="HandTowel_0" pos="2.435 2.75 1.177" quat="0 0 0 -1">
      <geom name="HandTowel_0_g0" type="box" group="1" size="0.1 0.008 0.16" pos="0 0.06 -0.13" rgba="0.327 0.299 0.321 1"/>
      <geom name="HandTowel_0_g1" type="box" group="1" size="0.1 0.008 0.112" pos="0 0.09 -0.082" rgba="0.327 0.299 0.321 1"/>
    </body>
    <body name="Shelf_0" pos="2.186 2.75 1.2921" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.748 0.643 0.48 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.4678 0.17 0" quat="1 0 0 0">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.174 0.185 0.23 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="1.41 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.61 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.56 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.65 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.65 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="SoapBar_0" pos="2.4447 0.4589 0.8498" quat="0.9651 -1e-05 -2e-05 -0.26187">
      <geom name="SoapBar_0_g0" type="ellipsoid" group="1" size="0.045 0.03 0.016" pos="0 0 0.016" rgba="0.813 0.864 0.973 1"/>
    </body>
    <body name="SprayBottle_0" pos="2.259 2.712 1.3221" quat="0.3387 3e-05 -1e-05 0.9409">
      <geom name="SprayBottle_0_g0" type="cylinder" group="1" size="0.038 0.09" pos="0 0 0.09" rgba="0.904 0.92 0.873 1"/>
      <geom name="SprayBottle_0_g1" type="cylinder" group="1" size="0.015 0.025" pos="0 0 0.205" rgba="0.93 0.93 0.91 1"/>
      <geom name="SprayBottle_0_g2" type="box" group="1" size="0.018 0.04 0.02" pos="0 0.015 0.245" rgba="0.233 0.589 0.876 1"/>
    </body>
    <body name="SoapBottle_0" pos="2.5933 1.0758 0.85" quat="0.93324 -1e-05 0 -0.35924">
      <geom name="SoapBottle_0_g0" type="box" group="1" size="0.04 0.025 0.07" pos="0 0 0.07" rgba="0.92 0.716 0.205 1"/>
      <geom name="SoapBottle_0_g1" type="cylinder" group="1" size="0.01 0.02" pos="0 0 0.16" rgba="0.93 0.93 0.91 1"/>
      <geom name="SoapBottle_0_g2" type="box" group="1" size="0.025 0.008 0.006" pos="0 0.01 0.18" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="ScrubBrush_0" pos="2.0498 2.6889 1.3221" quat="0.66966 0 5e-05 0.74267">
      <geom name="ScrubBrush_0_g0" type="cylinder" group="1" size="0.06 0.06" pos="0 0 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="ScrubBrush_0_g1" type="cylinder" group="1" size="0.012 0.12" pos="0 0 0.22" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="DishSponge_0" pos="2.5892 0.4679 0.85" quat="0.61727 0 0 -0.78675">
      <geom name="DishSponge_0_g0" type="box" group="1" size="0.05 0.035 0.012" pos="0 0 0.012" rgba="0.95 0.85 0.25 1"/>
      <geom name="DishSponge_0_g1" type="box" group="1" size="0.05 0.035 0.005" pos="0 0 0.029" rgba="0.25 0.55 0.3 1"/>
    </body>
    <body name="Watch_0" pos="0.5069 2.6379 0.73" quat="0.81189 0 0 -0.58382">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.445 0.284 0.173 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
