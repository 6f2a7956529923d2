<mujoco model="bathroom_train_13">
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
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bottle" file="bottle.obj"/>
    <mesh name="toilet_bowl" file="toilet_bowl.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="0.9 0.675 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.1 1.575 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.65 1.275 0.05" material="floor" pos="1.5 1.125 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.65 1.275 0.05" material="wall" pos="1.5 1.125 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.6 0.05 1.25" material="wall" pos="1.5 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.225 0.05 1.25" material="wall" pos="3.05 1.125 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.66 0.05 1.25" material="wall" pos="2.44 2.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.33 2.3 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.33 2.28 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="1 2.235 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.49 0.05 1.25" material="wall" pos="0.39 2.3 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.225 0.05 1.25" material="wall" pos="-0.05 1.125 1.25" euler="0 0 -1.5708"/>
    <body name="Bathtub_0" pos="0.38 1.3737 0" quat="0.70711 0 0 -0.70711">
      <geom name="Bathtub_0_g0" type="box" group="1" size="0.82631 0.37 0.05" pos="0 0 0.05" rgba="0.933 0.925 0.926 1"/>
      <geom name="Bathtub_0_g1" type="box" group="1" size="0.82631 0.03 0.275" pos="0 -0.34 0.275" rgba="0.933 0.925 0.926 1"/>
      <geom name="Bathtub_0_g2" type="box" group="1" size="0.82631 0.03 0.275" pos="0 0.34 0.275" rgba="0.933 0.925 0.926 1"/>
      <geom name="Bathtub_0_g3" type="box" group="1" size="0.03 0.37 0.275" pos="-0.79631 0 0.275" rgba="0.933 0.925 0.926 1"/>
      <geom name="Bathtub_0_g4" type="box" group="1" size="0.03 0.37 0.275" pos="0.79631 0 0.275" rgba="0.933 0.925 0.926 1"/>
      <geom name="Bathtub_0_g5" type="box" group="1" size="0.76631 0.31 0.003" pos="0 0 0.1" rgba="0.6 0.72 0.8 1"/>
    </body>
    <body name="Toilet_0" pos="2.5551 0.37 0" quat="1 0 0 0">
      <geom name="Toilet_0_g0" type="mesh" group="1" pos="0 0.08 0" mesh="toilet_bowl" rgba="0.932 0.932 0.911 1"/>
      <geom name="Toilet_0_g1" type="ellipsoid" group="1" size="0.2 0.25 0.018" pos="0 0.08 0.41" rgba="0.932 0.932 0.911 1"/>
      <geom name="Toilet_0_g2" type="box" group="1" size="0.2 0.1 0.2" pos="0 -0.25 0.5" rgba="0.932 0.932 0.911 1"/>
      <geom name="Toilet_0_g3" type="box" group="1" size="0.21 0.11 0.015" pos="0 -0.25 0.715" rgba="0.932 0.932 0.911 1"/>
    </body>
    <body name="Sink_0" pos="2.74 1.8221 0" quat="0.70711 0 0 0.70711">
      <geom name="Sink_0_g0" type="box" group="1" size="0.34 0.22 0.395" pos="0 -0.03 0.415" rgba="0.762 0.642 0.485 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.35 0.25 0.02" pos="0 0 0.83" rgba="0.862 0.874 0.804 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.851" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.18 0.95" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.13 1.04" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mirror_0" pos="3 1.8221 1.25" quat="0.70711 0 0 0.70711">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.35 0.012 0.32403" pos="0 0.012 0.32403" rgba="0.695 0.68 0.737 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.32 0.003 0.29403" pos="0 0.026 0.32403" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="TowelHolder_0" pos="0.8954 0 1.0539" quat="1 0 0 0">
      <geom name="TowelHolder_0_g0" type="box" group="1" size="0.012 0.04 0.02" pos="-0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g1" type="box" group="1" size="0.012 0.04 0.02" pos="0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g2" type="cylinder" group="1" size="0.01 0.3" pos="0 0.075 0.02" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Towel_0" pos="0.8954 0 1.0839" quat="1 0 0 0">
      <geom name="Towel_0_g0" type="box" group="1" size="0.26 0.008 0.32" pos="0 0.06 -0.29" rgba="0.919 0.887 0.944 1"/>
      <geom name="Towel_0_g1" type="box" group="1" size="0.26 0.008 0.224" pos="0 0.09 -0.194" rgba="0.919 0.887 0.944 1"/>
    </body>
    <body name="ToiletPaperHanger_0" pos="2.1051 0 0.7" quat="1 0 0 0">
      <geom name="ToiletPaperHanger_0_g0" type="box" group="1" size="0.02 0.02 0.03" pos="-0.075 0.02 0.03" rgba="0.68 0.7 0.73 1"/>
      <geom name="ToiletPaperHanger_0_g1" type="cylinder" group="1" size="0.008 0.07" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="ToiletPaper_0" pos="2.1051 0 0.7" quat="1 0 0 0">
      <geom name="ToiletPaper_0_g0" type="cylinder" group="1" size="0.055 0.05" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="ToiletPaper_0_g1" type="cylinder" group="1" size="0.02 0.051" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.6 0.5 0.38 1"/>
    </body>
    <body name="Shelf_0" pos="3 0.6286 1.3103" quat="0.70711 0 0 0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.538 0.405 0.238 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="GarbageCan_0" pos="2.83 0.9605 0" quat="0.70711 0 0 0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.148 0.173 0.226 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="2.035 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.385 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.335 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.425 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0.68 2.25 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="SoapBar_0" pos="2.8371 2.0997 0.8498" quat="0.07826 -3e-05 8e-05 -0.99693">
      <geom name="SoapBar_0_g0" type="ellipsoid" group="1" size="0.045 0.03 0.016" pos="0 0 0.016" rgba="0.963 0.96 0.926 1"/>
    </body>
    <body name="SprayBottle_0" pos="2.9599 0.7398 1.3403" quat="0.18383 -9e-05 1e-05 -0.98296">
      <geom name="SprayBottle_0_g0" type="cylinder" group="1" size="0.038 0.09" pos="0 0 0.09" rgba="0.902 0.53 0.146 1"/>
      <geom name="SprayBottle_0_g1" type="cylinder" group="1" size="0.015 0.025" pos="0 0 0.205" rgba="0.93 0.93 0.91 1"/>
      <geom name="SprayBottle_0_g2" type="box" group="1" size="0.018 0.04 0.02" pos="0 0.015 0.245" rgba="0.987 0.757 0.205 1"/>
    </body>
    <body name="SoapBottle_0" pos="2.9532 0.4383 1.3403" quat="0.9421 -1e-05 0 0.33534">
      <geom name="SoapBottle_0_g0" type="box" group="1" size="0.04 0.025 0.07" pos="0 0 0.07" rgba="0.825 0.189 0.176 1"/>
      <geom name="SoapBottle_0_g1" type="cylinder" group="1" size="0.01 0.02" pos="0 0 0.16" rgba="0.93 0.93 0.91 1"/>
      <geom name="SoapBottle_0_g2" type="box" group="1" size="0.025 0.008 0.006" pos="0 0.01 0.18" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="DishSponge_0" pos="2.9381 0.5651 1.3403" quat="0.99975 0 0 -0.0225">
      <geom name="DishSponge_0_g0" type="box" group="1" size="0.05 0.035 0.012" pos="0 0 0.012" rgba="0.95 0.85 0.25 1"/>
      <geom name="DishSponge_0_g1" type="box" group="1" size="0.05 0.035 0.005" pos="0 0 0.029" rgba="0.25 0.55 0.3 1"/>
    </body>
    <body name="Bottle_0" pos="2.5804 0.1346 0.73" quat="0.99791 0.00021 -0.00018 -0.06467">
      <geom name="Bottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bottle" rgba="0.523 0.7 0.876 1"/>
      <geom name="Bottle_0_g1" type="cylinder" group="1" size="0.013 0.012" pos="0 0 0.25" rgba="0.953 0.783 0.24 1"/>
    </body>
    <body name="Watch_0" pos="2.7186 1.5416 0.85" quat="0.65467 0 0 -0.75591">
      <geom name="Watch_0_g0" type="box" group="1" size="0.012 0.09 0.003" pos="0 0 0.003" rgba="0.416 0.266 0.214 1"/>
      <geom name="Watch_0_g1" type="cylinder" group="1" size="0.02 0.005" pos="0 0 0.008" rgba="0.68 0.7 0.73 1"/>
      <geom name="Watch_0_g2" type="cylinder" group="1" size="0.016 0.0005" pos="0 0 0.0135" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
