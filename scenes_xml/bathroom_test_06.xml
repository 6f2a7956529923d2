<mujoco model="bathroom_test_06">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.42 0.3 0.22" rgb2="0.38 0.27 0.2" width="64" height="64"/>
    <material name="floor" texture="floor" texrepeat="2 2" texuniform="true"/>
    <material name="wall" rgba="0.8 0.85 0.8 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bottle" file="bottle.obj"/>
    <mesh name="toilet_bowl" file="toilet_bowl.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="0.9 0.6 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.1 1.4 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.65 1.15 0.05" material="floor" pos="1.5 1 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.65 1.15 0.05" material="wall" pos="1.5 1 2.55"/>
    <geom name="shell_wall0_0" type="box" size="0.49 0.05 1.25" material="wall" pos="0.39 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.33 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.33 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="1.66 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.66 0.05 1.25" material="wall" pos="2.44 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.1 0.05 1.25" material="wall" pos="3.05 1 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.6 0.05 1.25" material="wall" pos="1.5 2.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.1 0.05 1.25" material="wall" pos="-0.05 1 1.25" euler="0 0 -1.5708"/>
    <body name="Bathtub_0" pos="2.62 0.7815 0" quat="0.70711 0 0 0.70711">
      <geom name="Bathtub_0_g0" type="box" group="1" size="0.78153 0.37 0.05" pos="0 0 0.05" rgba="0.939 0.939 0.9 1"/>
      <geom name="Bathtub_0_g1" type="box" group="1" size="0.78153 0.03 0.275" pos="0 -0.34 0.275" rgba="0.939 0.939 0.9 1"/>
      <geom name="Bathtub_0_g2" type="box" group="1" size="0.78153 0.03 0.275" pos="0 0.34 0.275" rgba="0.939 0.939 0.9 1"/>
      <geom name="Bathtub_0_g3" type="box" group="1" size="0.03 0.37 0.275" pos="-0.75153 0 0.275" rgba="0.939 0.939 0.9 1"/>
      <geom name="Bathtub_0_g4" type="box" group="1" size="0.03 0.37 0.275" pos="0.75153 0 0.275" rgba="0.939 0.939 0.9 1"/>
      <geom name="Bathtub_0_g5" type="box" group="1" size="0.72153 0.31 0.003" pos="0 0 0.1" rgba="0.6 0.72 0.8 1"/>
    </body>
    <body name="Toilet_0" pos="1.9818 1.63 0" quat="0 0 0 -1">
      <geom name="Toilet_0_g0" type="mesh" group="1" pos="0 0.08 0" mesh="toilet_bowl" rgba="0.938 0.942 0.929 1"/>
      <geom name="Toilet_0_g1" type="ellipsoid" group="1" size="0.2 0.25 0.018" pos="0 0.08 0.41" rgba="0.938 0.942 0.929 1"/>
      <geom name="Toilet_0_g2" type="box" group="1" size="0.2 0.1 0.2" pos="0 -0.25 0.5" rgba="0.938 0.942 0.929 1"/>
      <geom name="Toilet_0_g3" type="box" group="1" size="0.21 0.11 0.015" pos="0 -0.25 0.715" rgba="0.938 0.942 0.929 1"/>
    </body>
    <body name="Sink_0" pos="0.5966 1.74 0" quat="0 0 0 -1">
      <geom name="Sink_0_g0" type="box" group="1" size="0.29 0.22 0.395" pos="0 -0.03 0.415" rgba="0.398 0.291 0.172 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.3 0.25 0.02" pos="0 0 0.83" rgba="0.823 0.835 0.806 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.18 0.16 0.004" pos="0 0.02 0.851" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.18 0.95" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.13 1.04" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Mirror_0" pos="0.5966 2 1.25" quat="0 0 0 -1">
      <geom name="Mirror_0_g0" type="box" group="1" size="0.3 0.012 0.31547" pos="0 0.012 0.31547" rgba="0.516 0.417 0.245 1"/>
      <geom name="Mirror_0_g1" type="box" group="1" size="0.27 0.003 0.28547" pos="0 0.026 0.31547" rgba="0.72 0.8 0.86 1"/>
    </body>
    <body name="TowelHolder_0" pos="0.4998 2 1.1629" quat="0 0 0 -1">
      <geom name="TowelHolder_0_g0" type="box" group="1" size="0.012 0.04 0.02" pos="-0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g1" type="box" group="1" size="0.012 0.04 0.02" pos="0.3 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="TowelHolder_0_g2" type="cylinder" group="1" size="0.01 0.3" pos="0 0.075 0.02" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Towel_0" pos="0.4998 2 1.1929" quat="0 0 0 -1">
      <geom name="Towel_0_g0" type="box" group="1" size="0.26 0.008 0.32" pos="0 0.06 -0.29" rgba="0.99 0.969 0.884 1"/>
      <geom name="Towel_0_g1" type="box" group="1" size="0.26 0.008 0.224" pos="0 0.09 -0.194" rgba="0.99 0.969 0.884 1"/>
    </body>
    <body name="ToiletPaperHanger_0" pos="1.5318 2 0.7" quat="0 0 0 -1">
      <geom name="ToiletPaperHanger_0_g0" type="box" group="1" size="0.02 0.02 0.03" pos="-0.075 0.02 0.03" rgba="0.68 0.7 0.73 1"/>
      <geom name="ToiletPaperHanger_0_g1" type="cylinder" group="1" size="0.008 0.07" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="ToiletPaper_0" pos="1.5318 2 0.7" quat="0 0 0 -1">
      <geom name="ToiletPaper_0_g0" type="cylinder" group="1" size="0.055 0.05" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.93 0.93 0.91 1"/>
      <geom name="ToiletPaper_0_g1" type="cylinder" group="1" size="0.02 0.051" pos="0 0.065 0" euler="0 1.5708 0" rgba="0.6 0.5 0.38 1"/>
    </body>
    <body name="HandTowelHolder_0" pos="2.1558 2 1.0158" quat="0 0 0 -1">
      <geom name="HandTowelHolder_0_g0" type="box" group="1" size="0.012 0.04 0.02" pos="-0.12 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="HandTowelHolder_0_g1" type="box" group="1" size="0.012 0.04 0.02" pos="0.12 0.04 0.02" rgba="0.68 0.7 0.73 1"/>
      <geom name="HandTowelHolder_0_g2" type="cylinder" group="1" size="0.01 0.12" pos="0 0.075 0.02" euler="0 1.5708 0" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="HandTowel_0" pos="2.1558 2 1.0458" quat="0 0 0 -1">
      <geom name="HandTowel_0_g0" type="box" group="1" size="0.1 0.008 0.16" pos="0 0.06 -0.13" rgba="0.428 0.475 0.399 1"/>
      <geom name="HandTowel_0_g1" type="box" group="1" size="0.1 0.008 0.112" pos="0 0.09 -0.082" rgba="0.428 0.475 0.399 1"/>
    </body>
    <body name="Shelf_0" pos="0 0.5207 1.1511" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.3 0.12 0.015" pos="0 0 0.015" rgba="0.43 0.271 0.179 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.22 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="3 0.965 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.525 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.475 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.565 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.98 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="SoapBar_0" pos="0.0324 0.4049 1.1809" quat="0.6345 5e-05 4e-05 0.77293">
      <geom name="SoapBar_0_g0" type="ellipsoid" group="1" size="0.045 0.03 0.016" pos="0 0 0.016" rgba="0.956 0.93 0.917 1"/>
    </body>
    <body name="SprayBottle_0" pos="0.0542 0.7342 1.1811" quat="0.00869 2e-05 0 0.99996">
      <geom name="SprayBottle_0_g0" type="cylinder" group="1" size="0.038 0.09" pos="0 0 0.09" rgba="0.933 0.769 0.169 1"/>
      <geom name="SprayBottle_0_g1" type="cylinder" group="1" size="0.015 0.025" pos="0 0 0.205" rgba="0.93 0.93 0.91 1"/>
      <geom name="SprayBottle_0_g2" type="box" group="1" size="0.018 0.04 0.02" pos="0 0.015 0.245" rgba="0.58 0.289 0.668 1"/>
    </body>
    <body name="Bottle_0" pos="1.9803 1.88 0.73" quat="0.22308 0.00022 0.00018 0.9748">
      <geom name="Bottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bottle" rgba="0.466 0.671 0.867 1"/>
      <geom name="Bottle_0_g1" type="cylinder" group="1" size="0.013 0.012" pos="0 0 0.25" rgba="0.861 0.229 0.19 1"/>
    </body>
    <body name="Candle_0" pos="0.0315 0.2826 1.1811" quat="0.87706 1e-05 -8e-05 0.48037">
      <geom name="Candle_0_g0" type="cylinder" group="1" size="0.03 0.05" pos="0 0 0.05" rgba="0.803 0.232 0.199 1"/>
      <geom name="Candle_0_g1" type="cylinder" group="1" size="0.003 0.008" pos="0 0 0.108" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="SoapBottle_0" pos="1.8809 1.8942 0.73" quat="0.58737 0 0 0.80932">
      <geom name="SoapBottle_0_g0" type="box" group="1" size="0.04 0.025 0.07" pos="0 0 0.07" rgba="0.866 0.514 0.112 1"/>
      <geom name="SoapBottle_0_g1" type="cylinder" group="1" size="0.01 0.02" pos="0 0 0.16" rgba="0.93 0.93 0.91 1"/>
      <geom name="SoapBottle_0_g2" type="box" group="1" size="0.025 0.008 0.006" pos="0 0.01 0.18" rgba="0.93 0.93 0.91 1"/>
    </body>
  </worldbody>
</mujoco>
