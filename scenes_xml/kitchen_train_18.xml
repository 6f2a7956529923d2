<mujoco model="kitchen_train_18">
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
    <material name="wall" rgba="0.85 0.88 0.9 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="kettle" file="kettle.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="pot" file="pot.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.05 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.45 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="1.9 2.15 0.05" material="floor" pos="1.75 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="1.9 2.15 0.05" material="wall" pos="1.75 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.1 0.05 1.25" material="wall" pos="3.55 2 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.85 0.05 1.25" material="wall" pos="1.75 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.275 0.05 1.25" material="wall" pos="-0.05 2.825 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 1.1 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 1.1 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 0.77 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.375 0.05 1.25" material="wall" pos="-0.05 0.275 1.25" euler="0 0 -1.5708"/>
    <body name="Fridge_0" pos="3.15 0.36 0" quat="0.70711 0 0 0.70711">
      <geom name="Fridge_0_g0" type="box" group="1" size="0.36 0.34 0.87958" pos="0 0 0.87958" rgba="0.938 0.921 0.915 1"/>
      <geom name="Fridge_0_g1" type="box" group="1" size="0.35 0.004 0.006" pos="0 0.342 1.09069" rgba="0.18 0.18 0.2 1"/>
      <geom name="Fridge_0_g2" type="box" group="1" size="0.012 0.02 0.22" pos="0.29 0.36 1.40734" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fridge_0_g3" type="box" group="1" size="0.012 0.02 0.16" pos="0.29 0.36 0.79163" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="StoveBurner_0" pos="3.19 1.1 0" quat="0.70711 0 0 0.70711">
      <geom name="StoveBurner_0_g0" type="box" group="1" size="0.38 0.3 0.44" pos="0 0 0.44" rgba="0.929 0.935 0.905 1"/>
      <geom name="StoveBurner_0_g1" type="box" group="1" size="0.32 0.005 0.18" pos="0 0.304 0.45" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g2" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g3" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g4" type="cylinder" group="1" size="0.085 0.006" pos="0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g5" type="cylinder" group="1" size="0.085 0.006" pos="0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CounterTop_0" pos="3.18 2.23 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_0_g0" type="box" group="1" size="0.69 0.27 0.42" pos="0 -0.03 0.46" rgba="0.641 0.491 0.302 1"/>
      <geom name="CounterTop_0_g1" type="box" group="1" size="0.69 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_0_g2" type="box" group="1" size="0.7 0.3 0.02" pos="0 0 0.88" rgba="0.963 0.957 0.952 1"/>
      <geom name="CounterTop_0_g3" type="box" group="1" size="0.64 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_1" pos="2.75 3.68 0" quat="0 0 0 -1">
      <geom name="CounterTop_1_g0" type="box" group="1" size="0.69 0.27 0.42" pos="0 -0.03 0.46" rgba="0.524 0.367 0.201 1"/>
      <geom name="CounterTop_1_g1" type="box" group="1" size="0.69 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_1_g2" type="box" group="1" size="0.7 0.3 0.02" pos="0 0 0.88" rgba="0.891 0.843 0.771 1"/>
      <geom name="CounterTop_1_g3" type="box" group="1" size="0.64 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Sink_0" pos="1 3.69 0" quat="0 0 0 -1">
      <geom name="Sink_0_g0" type="box" group="1" size="0.44 0.27 0.42" pos="0 -0.03 0.44" rgba="0.639 0.491 0.347 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.45 0.3 0.02" pos="0 0 0.88" rgba="0.924 0.902 0.925 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.901" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.23 1" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.18 1.09" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_2" pos="0.32 2.65 0" quat="0.70711 0 0 -0.70711">
      <geom name="CounterTop_2_g0" type="box" group="1" size="0.69 0.27 0.42" pos="0 -0.03 0.46" rgba="0.579 0.359 0.249 1"/>
      <geom name="CounterTop_2_g1" type="box" group="1" size="0.69 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_2_g2" type="box" group="1" size="0.7 0.3 0.02" pos="0 0 0.88" rgba="0.654 0.534 0.547 1"/>
      <geom name="CounterTop_2_g3" type="box" group="1" size="0.64 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_3" pos="1.7 0.32 0" quat="1 0 0 0">
      <geom name="CounterTop_3_g0" type="box" group="1" size="0.69 0.27 0.42" pos="0 -0.03 0.46" rgba="0.82 0.693 0.482 1"/>
      <geom name="CounterTop_3_g1" type="box" group="1" size="0.69 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_3_g2" type="box" group="1" size="0.7 0.3 0.02" pos="0 0 0.88" rgba="0.929 0.916 0.904 1"/>
      <geom name="CounterTop_3_g3" type="box" group="1" size="0.64 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_0" pos="1 4 1.45" quat="0 0 0 -1">
      <geom name="Cabinet_0_g0" type="box" group="1" size="0.45 0.17 0.33" pos="0 0 0.33" rgba="0.401 0.252 0.176 1"/>
      <geom name="Cabinet_0_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_0_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_0_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_1" pos="1.7 0 1.45" quat="1 0 0 0">
      <geom name="Cabinet_1_g0" type="box" group="1" size="0.7 0.17 0.33" pos="0 0 0.33" rgba="0.397 0.278 0.166 1"/>
      <geom name="Cabinet_1_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_1_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_1_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="GarbageCan_0" pos="0.17 3.6118 0" quat="0.70711 0 0 -0.70711">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.947 0.948 0.94 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="2.01 4 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.5 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.45 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.54 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.45 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Toaster_0" pos="3.2726 2.7121 0.9" quat="0.40985 0 0 0.91215">
      <geom name="Toaster_0_g0" type="box" group="1" size="0.14 0.085 0.095" pos="0 0 0.1" rgba="0.742 0.231 0.215 1"/>
      <geom name="Toaster_0_g1" type="box" group="1" size="0.1 0.016 0.004" pos="0 -0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g2" type="box" group="1" size="0.1 0.016 0.004" pos="0 0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g3" type="box" group="1" size="0.012 0.02 0.03" pos="0.153 0 0.15" rgba="0.18 0.18 0.2 1"/>
      <geom name="Toaster_0_g4" type="box" group="1" size="0.12 0.07 0.005" pos="0 0 0.005" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CoffeeMachine_0" pos="2.2705 3.7146 0.9" quat="0.4072 0 1e-05 -0.91334">
      <geom name="CoffeeMachine_0_g0" type="box" group="1" size="0.12 0.14 0.015" pos="0 0 0.015" rgba="0.93 0.909 0.938 1"/>
      <geom name="CoffeeMachine_0_g1" type="box" group="1" size="0.12 0.05 0.17" pos="0 -0.09 0.17" rgba="0.93 0.909 0.938 1"/>
      <geom name="CoffeeMachine_0_g2" type="box" group="1" size="0.12 0.14 0.04" pos="0 0 0.34" rgba="0.93 0.909 0.938 1"/>
      <geom name="CoffeeMachine_0_g3" type="cylinder" group="1" size="0.06 0.07" pos="0 0.04 0.1" rgba="0.25 0.15 0.1 1"/>
      <geom name="CoffeeMachine_0_g4" type="cylinder" group="1" size="0.062 0.01" pos="0 0.04 0.17" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Microwave_0" pos="0.3683 2.5859 0.9" quat="0.76333 0 0 0.646">
      <geom name="Microwave_0_g0" type="box" group="1" size="0.25 0.18 0.15" pos="0 0 0.15" rgba="0.178 0.18 0.198 1"/>
      <geom name="Microwave_0_g1" type="box" group="1" size="0.15 0.004 0.1" pos="-0.05 0.182 0.15" rgba="0.07 0.07 0.08 1"/>
      <geom name="Microwave_0_g2" type="box" group="1" size="0.04 0.004 0.1" pos="0.19 0.182 0.15" rgba="0.4 0.42 0.45 1"/>
    </body>
    <body name="Bread_0" pos="2.7214 3.5478 0.9" quat="0.97698 0 0 0.21331">
      <geom name="Bread_0_g0" type="box" group="1" size="0.13 0.06 0.04" pos="0 0 0.04" rgba="0.577 0.347 0.178 1"/>
      <geom name="Bread_0_g1" type="ellipsoid" group="1" size="0.13 0.06 0.035" pos="0 0 0.075" rgba="0.577 0.347 0.178 1"/>
      <geom name="Bread_0_g2" type="box" group="1" size="0.002 0.055 0.05" pos="0.131 0 0.055" rgba="0.95 0.88 0.7 1"/>
    </body>
    <body name="Mug_0" pos="1.9978 0.3986 0.9" quat="0.59598 -7e-05 4e-05 0.803">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.934 0.788 0.174 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.934 0.788 0.174 1"/>
    </body>
    <body name="Apple_0" pos="3.1103 1.0784 0.8801" quat="0.91665 0.02147 0.04969 -0.396">
      <geom name="Apple_0_g0" type="sphere" group="1" size="0.04" pos="0 0 0.04" rgba="0.525 0.763 0.217 1"/>
      <geom name="Apple_0_g1" type="cylinder" group="1" size="0.004 0.01" pos="0 0 0.085" rgba="0.35 0.22 0.1 1"/>
      <geom name="Apple_0_g2" type="ellipsoid" group="1" size="0.012 0.006 0.003" pos="0.01 0 0.088" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Spatula_0" pos="3.1429 0.8587 0.891" quat="0.96645 0.00044 0.00013 0.25684">
      <geom name="Spatula_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.567 0.42 0.196 1"/>
      <geom name="Spatula_0_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
    <body name="DishSponge_0" pos="2.1588 0.1274 0.9" quat="0.02035 0 0 0.99979">
      <geom name="DishSponge_0_g0" type="box" group="1" size="0.05 0.035 0.012" pos="0 0 0.012" rgba="0.95 0.85 0.25 1"/>
      <geom name="DishSponge_0_g1" type="box" group="1" size="0.05 0.035 0.005" pos="0 0 0.029" rgba="0.25 0.55 0.3 1"/>
    </body>
    <body name="ButterKnife_0" pos="3.0022 3.8743 0.8999" quat="0.99995 0 0.00032 0.0095">
      <geom name="ButterKnife_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="ButterKnife_0_g1" type="box" group="1" size="0.05 0.009 0.002" pos="0.08 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Pan_0" pos="3.2112 2.2784 0.9" quat="0.81828 -1e-05 3e-05 -0.57482">
      <geom name="Pan_0_g0" type="cylinder" group="1" size="0.12 0.022" pos="0 0 0.022" rgba="0.617 0.23 0.214 1"/>
      <geom name="Pan_0_g1" type="cylinder" group="1" size="0.108 0.001" pos="0 0 0.0445" rgba="0.18 0.18 0.2 1"/>
      <geom name="Pan_0_g2" type="box" group="1" size="0.09 0.012 0.008" pos="0.2 0 0.035" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Plate_0" pos="1.6399 0.3584 0.9" quat="0.94995 0 -3e-05 0.31239">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.927 0.934 0.897 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.927 0.934 0.897 1"/>
    </body>
    <body name="CellPhone_0" pos="0.673 3.6964 0.9" quat="0.89118 0 0 0.45365">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.167 0.164 0.163 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Fork_0" pos="0.1239 3.1094 0.8999" quat="0.5927 -0.0002 0.00015 0.80542">
      <geom name="Fork_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fork_0_g1" type="box" group="1" size="0.03 0.012 0.002" pos="0.075 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Kettle_0" pos="3.2764 1.2782 0.8919" quat="1 -5e-05 -0.00018 -0.00086">
      <geom name="Kettle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="kettle" rgba="0.192 0.191 0.183 1"/>
      <geom name="Kettle_0_g1" type="sphere" group="1" size="0.015" pos="0 0 0.2" rgba="0.07 0.07 0.08 1"/>
      <geom name="Kettle_0_g2" type="box" group="1" size="0.012 0.012 0.05" pos="-0.1 0 0.12" euler="0 -0.3 0" rgba="0.07 0.07 0.08 1"/>
      <geom name="Kettle_0_g3" type="box" group="1" size="0.06 0.012 0.01" pos="0.05 0 0.22" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Spoon_0" pos="1.2827 3.6423 0.9" quat="0.65269 6e-05 5e-05 -0.75763">
      <geom name="Spoon_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="Spoon_0_g1" type="ellipsoid" group="1" size="0.03 0.018 0.004" pos="0.08 0 0.004" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="HousePlant_0" pos="1.1947 0.3326 0.9" quat="0.06361 4e-05 0 0.99797">
      <geom name="HousePlant_0_g0" type="cylinder" group="1" size="0.06 0.05" pos="0 0 0.05" rgba="0.7 0.375 0.29 1"/>
      <geom name="HousePlant_0_g1" type="sphere" group="1" size="0.09" pos="0 0 0.17" rgba="0.197 0.519 0.162 1"/>
    </body>
    <body name="Pot_0" pos="3.1592 1.7277 0.9" quat="0.02326 -1e-05 -5e-05 -0.99973">
      <geom name="Pot_0_g0" type="mesh" group="1" pos="0 0 0" mesh="pot" rgba="0.167 0.208 0.226 1"/>
      <geom name="Pot_0_g1" type="box" group="1" size="0.04 0.012 0.008" pos="0.135 0 0.12" rgba="0.18 0.18 0.2 1"/>
      <geom name="Pot_0_g2" type="box" group="1" size="0.04 0.012 0.008" pos="-0.135 0 0.12" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CoffeeMachine_1" pos="3.0469 3.6843 0.9" quat="0.61799 0 0 0.78618">
      <geom name="CoffeeMachine_1_g0" type="box" group="1" size="0.12 0.14 0.015" pos="0 0 0.015" rgba="0.196 0.182 0.17 1"/>
      <geom name="CoffeeMachine_1_g1" type="box" group="1" size="0.12 0.05 0.17" pos="0 -0.09 0.17" rgba="0.196 0.182 0.17 1"/>
      <geom name="CoffeeMachine_1_g2" type="box" group="1" size="0.12 0.14 0.04" pos="0 0 0.34" rgba="0.196 0.182 0.17 1"/>
      <geom name="CoffeeMachine_1_g3" type="cylinder" group="1" size="0.06 0.07" pos="0 0.04 0.1" rgba="0.25 0.15 0.1 1"/>
      <geom name="CoffeeMachine_1_g4" type="cylinder" group="1" size="0.062 0.01" pos="0 0.04 0.17" rgba="0.07 0.07 0.08 1"/>
    </body>
  </worldbody>
</mujoco>
