<mujoco model="kitchen_val_02">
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
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bottle" file="bottle.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="wine_bottle" file="wine_bottle.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.275 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.975 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.275 2.4 0.05" material="floor" pos="2.125 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.275 2.4 0.05" material="wall" pos="2.125 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.225 0.05 1.25" material="wall" pos="2.125 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.35 0.05 1.25" material="wall" pos="4.3 2.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.725 0.05 1.25" material="wall" pos="3.625 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.45 4.55 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.45 4.53 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="2.12 4.485 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="1.05 0.05 1.25" material="wall" pos="0.95 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.35 0.05 1.25" material="wall" pos="-0.05 2.25 1.25" euler="0 0 -1.5708"/>
    <body name="CounterTop_0" pos="3.93 0.4 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_0_g0" type="box" group="1" size="0.39 0.27 0.42" pos="0 -0.03 0.46" rgba="0.776 0.663 0.466 1"/>
      <geom name="CounterTop_0_g1" type="box" group="1" size="0.39 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_0_g2" type="box" group="1" size="0.4 0.3 0.02" pos="0 0 0.88" rgba="0.96 0.91 0.966 1"/>
      <geom name="CounterTop_0_g3" type="box" group="1" size="0.34 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="StoveBurner_0" pos="3.94 1.18 0" quat="0.70711 0 0 0.70711">
      <geom name="StoveBurner_0_g0" type="box" group="1" size="0.38 0.3 0.44" pos="0 0 0.44" rgba="0.679 0.683 0.722 1"/>
      <geom name="StoveBurner_0_g1" type="box" group="1" size="0.32 0.005 0.18" pos="0 0.304 0.45" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g2" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g3" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g4" type="cylinder" group="1" size="0.085 0.006" pos="0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g5" type="cylinder" group="1" size="0.085 0.006" pos="0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CounterTop_1" pos="3.93 2.06 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_1_g0" type="box" group="1" size="0.49 0.27 0.42" pos="0 -0.03 0.46" rgba="0.642 0.503 0.308 1"/>
      <geom name="CounterTop_1_g1" type="box" group="1" size="0.49 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_1_g2" type="box" group="1" size="0.5 0.3 0.02" pos="0 0 0.88" rgba="0.653 0.595 0.514 1"/>
      <geom name="CounterTop_1_g3" type="box" group="1" size="0.44 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Sink_0" pos="3.94 3.01 0" quat="0.70711 0 0 0.70711">
      <geom name="Sink_0_g0" type="box" group="1" size="0.44 0.27 0.42" pos="0 -0.03 0.44" rgba="0.622 0.525 0.298 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.45 0.3 0.02" pos="0 0 0.88" rgba="0.865 0.851 0.804 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.901" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.23 1" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.18 1.09" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Fridge_0" pos="3.9 3.82 0" quat="0.70711 0 0 0.70711">
      <geom name="Fridge_0_g0" type="box" group="1" size="0.36 0.34 0.92553" pos="0 0 0.92553" rgba="0.839 0.833 0.816 1"/>
      <geom name="Fridge_0_g1" type="box" group="1" size="0.35 0.004 0.006" pos="0 0.342 1.14765" rgba="0.18 0.18 0.2 1"/>
      <geom name="Fridge_0_g2" type="box" group="1" size="0.012 0.02 0.22" pos="0.29 0.36 1.48084" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fridge_0_g3" type="box" group="1" size="0.012 0.02 0.16" pos="0.29 0.36 0.83297" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_0" pos="4.25 3.01 1.45" quat="0.70711 0 0 0.70711">
      <geom name="Cabinet_0_g0" type="box" group="1" size="0.45 0.17 0.33" pos="0 0 0.33" rgba="0.572 0.387 0.234 1"/>
      <geom name="Cabinet_0_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_0_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_0_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.5873 4.33 0" quat="0 0 0 -1">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.958 0.924 0.928 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="4.25 1.475 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.585 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.535 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.625 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="2.55 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.64 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.59 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.68 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="1.8 4.5 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Toaster_0" pos="3.9797 2.2305 0.9" quat="0.04557 0 0 -0.99896">
      <geom name="Toaster_0_g0" type="box" group="1" size="0.14 0.085 0.095" pos="0 0 0.1" rgba="0.203 0.177 0.189 1"/>
      <geom name="Toaster_0_g1" type="box" group="1" size="0.1 0.016 0.004" pos="0 -0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g2" type="box" group="1" size="0.1 0.016 0.004" pos="0 0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g3" type="box" group="1" size="0.012 0.02 0.03" pos="0.153 0 0.15" rgba="0.18 0.18 0.2 1"/>
      <geom name="Toaster_0_g4" type="box" group="1" size="0.12 0.07 0.005" pos="0 0 0.005" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CoffeeMachine_0" pos="3.8993 1.7942 0.9" quat="0.67257 0 0 -0.74003">
      <geom name="CoffeeMachine_0_g0" type="box" group="1" size="0.12 0.14 0.015" pos="0 0 0.015" rgba="0.908 0.96 0.915 1"/>
      <geom name="CoffeeMachine_0_g1" type="box" group="1" size="0.12 0.05 0.17" pos="0 -0.09 0.17" rgba="0.908 0.96 0.915 1"/>
      <geom name="CoffeeMachine_0_g2" type="box" group="1" size="0.12 0.14 0.04" pos="0 0 0.34" rgba="0.908 0.96 0.915 1"/>
      <geom name="CoffeeMachine_0_g3" type="cylinder" group="1" size="0.06 0.07" pos="0 0.04 0.1" rgba="0.25 0.15 0.1 1"/>
      <geom name="CoffeeMachine_0_g4" type="cylinder" group="1" size="0.062 0.01" pos="0 0.04 0.17" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Microwave_0" pos="3.9074 0.4331 0.9" quat="0.60084 0 0 -0.79937">
      <geom name="Microwave_0_g0" type="box" group="1" size="0.25 0.18 0.15" pos="0 0 0.15" rgba="0.665 0.687 0.738 1"/>
      <geom name="Microwave_0_g1" type="box" group="1" size="0.15 0.004 0.1" pos="-0.05 0.182 0.15" rgba="0.07 0.07 0.08 1"/>
      <geom name="Microwave_0_g2" type="box" group="1" size="0.04 0.004 0.1" pos="0.19 0.182 0.15" rgba="0.4 0.42 0.45 1"/>
    </body>
    <body name="Bread_0" pos="3.9615 1.1073 0.8883" quat="0.55487 -0.02781 0.0109 0.8314">
      <geom name="Bread_0_g0" type="box" group="1" size="0.13 0.06 0.04" pos="0 0 0.04" rgba="0.697 0.422 0.176 1"/>
      <geom name="Bread_0_g1" type="ellipsoid" group="1" size="0.13 0.06 0.035" pos="0 0 0.075" rgba="0.697 0.422 0.176 1"/>
      <geom name="Bread_0_g2" type="box" group="1" size="0.002 0.055 0.05" pos="0.131 0 0.055" rgba="0.95 0.88 0.7 1"/>
    </body>
    <body name="Mug_0" pos="4.1247 2.6815 0.9" quat="0.70755 -3e-05 0.00011 0.70667">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.318 0.662 0.359 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.318 0.662 0.359 1"/>
    </body>
    <body name="Apple_0" pos="3.8636 3.3101 0.9001" quat="0.36639 0.05088 0.02007 -0.92885">
      <geom name="Apple_0_g0" type="sphere" group="1" size="0.04" pos="0 0 0.04" rgba="0.589 0.768 0.211 1"/>
      <geom name="Apple_0_g1" type="cylinder" group="1" size="0.004 0.01" pos="0 0 0.085" rgba="0.35 0.22 0.1 1"/>
      <geom name="Apple_0_g2" type="ellipsoid" group="1" size="0.012 0.006 0.003" pos="0.01 0 0.088" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Spatula_0" pos="3.9853 1.3855 0.891" quat="0.98105 -0.0008 0.00017 0.19373">
      <geom name="Spatula_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.103 0.064 0.065 1"/>
      <geom name="Spatula_0_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
    <body name="Cup_0" pos="3.76 2.023 0.9" quat="0.16698 -7e-05 1e-05 -0.98596">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.273 0.724 0.341 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Potato_0" pos="3.8962 2.039 0.8998" quat="0.99745 1e-05 0 -0.07134">
      <geom name="Potato_0_g0" type="ellipsoid" group="1" size="0.055 0.035 0.03" pos="0 0 0.03" rgba="0.68 0.52 0.32 1"/>
    </body>
    <body name="Fork_0" pos="3.976 2.6343 0.8999" quat="0.19521 -0.00025 5e-05 0.98076">
      <geom name="Fork_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fork_0_g1" type="box" group="1" size="0.03 0.012 0.002" pos="0.075 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Bottle_0" pos="3.9246 2.4406 0.9" quat="0.37581 -7e-05 -0.00027 -0.9267">
      <geom name="Bottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bottle" rgba="0.906 0.951 0.903 1"/>
      <geom name="Bottle_0_g1" type="cylinder" group="1" size="0.013 0.012" pos="0 0 0.25" rgba="0.929 0.743 0.202 1"/>
    </body>
    <body name="WineBottle_0" pos="3.7379 2.6813 0.9" quat="0.72325 0 0 0.69058">
      <geom name="WineBottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="wine_bottle" rgba="0.074 0.272 0.12 1"/>
      <geom name="WineBottle_0_g1" type="cylinder" group="1" size="0.038 0.04" pos="0 0 0.12" rgba="0.92 0.88 0.75 1"/>
    </body>
    <body name="SoapBottle_0" pos="3.7293 1.279 0.88" quat="0.83848 0 0 -0.54493">
      <geom name="SoapBottle_0_g0" type="box" group="1" size="0.04 0.025 0.07" pos="0 0 0.07" rgba="0.284 0.738 0.386 1"/>
      <geom name="SoapBottle_0_g1" type="cylinder" group="1" size="0.01 0.02" pos="0 0 0.16" rgba="0.93 0.93 0.91 1"/>
      <geom name="SoapBottle_0_g2" type="box" group="1" size="0.025 0.008 0.006" pos="0 0.01 0.18" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Egg_0" pos="4.0052 3.3803 0.8998" quat="0.8913 -0.00019 0.0002 -0.45341">
      <geom name="Egg_0_g0" type="ellipsoid" group="1" size="0.03 0.022 0.022" pos="0 0 0.022" rgba="0.95 0.9 0.8 1"/>
    </body>
  </worldbody>
</mujoco>
