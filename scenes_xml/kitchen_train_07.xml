<mujoco model="kitchen_train_07">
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
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="kettle" file="kettle.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="pot" file="pot.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.425 1.35 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.325 3.15 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.525 2.4 0.05" material="floor" pos="2.375 2.25 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.525 2.4 0.05" material="wall" pos="2.375 2.25 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.475 0.05 1.25" material="wall" pos="2.375 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="2.35 0.05 1.25" material="wall" pos="4.8 2.25 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.475 0.05 1.25" material="wall" pos="2.375 4.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.615 0.05 1.25" material="wall" pos="-0.05 2.985 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel3_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 0.92 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door3_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 0.92 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle3_0" type="box" size="0.06 0.02 0.012" pos="0.015 0.59 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall3_1" type="box" size="0.285 0.05 1.25" material="wall" pos="-0.05 0.185 1.25" euler="0 0 -1.5708"/>
    <body name="Fridge_0" pos="1.36 0.35 0" quat="1 0 0 0">
      <geom name="Fridge_0_g0" type="box" group="1" size="0.36 0.34 0.88452" pos="0 0 0.88452" rgba="0.859 0.853 0.815 1"/>
      <geom name="Fridge_0_g1" type="box" group="1" size="0.35 0.004 0.006" pos="0 0.342 1.09681" rgba="0.18 0.18 0.2 1"/>
      <geom name="Fridge_0_g2" type="box" group="1" size="0.012 0.02 0.22" pos="0.29 0.36 1.41523" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fridge_0_g3" type="box" group="1" size="0.012 0.02 0.16" pos="0.29 0.36 0.79607" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="StoveBurner_0" pos="2.1 0.31 0" quat="1 0 0 0">
      <geom name="StoveBurner_0_g0" type="box" group="1" size="0.38 0.3 0.44" pos="0 0 0.44" rgba="0.2 0.182 0.201 1"/>
      <geom name="StoveBurner_0_g1" type="box" group="1" size="0.32 0.005 0.18" pos="0 0.304 0.45" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g2" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g3" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g4" type="cylinder" group="1" size="0.085 0.006" pos="0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g5" type="cylinder" group="1" size="0.085 0.006" pos="0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CounterTop_0" pos="3.18 0.32 0" quat="1 0 0 0">
      <geom name="CounterTop_0_g0" type="box" group="1" size="0.69 0.27 0.42" pos="0 -0.03 0.46" rgba="0.558 0.385 0.201 1"/>
      <geom name="CounterTop_0_g1" type="box" group="1" size="0.69 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_0_g2" type="box" group="1" size="0.7 0.3 0.02" pos="0 0 0.88" rgba="0.871 0.873 0.822 1"/>
      <geom name="CounterTop_0_g3" type="box" group="1" size="0.64 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_1" pos="4.43 0.5 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_1_g0" type="box" group="1" size="0.49 0.27 0.42" pos="0 -0.03 0.46" rgba="0.8 0.698 0.489 1"/>
      <geom name="CounterTop_1_g1" type="box" group="1" size="0.49 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_1_g2" type="box" group="1" size="0.5 0.3 0.02" pos="0 0 0.88" rgba="0.896 0.948 0.968 1"/>
      <geom name="CounterTop_1_g3" type="box" group="1" size="0.44 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Sink_0" pos="4.44 1.45 0" quat="0.70711 0 0 0.70711">
      <geom name="Sink_0_g0" type="box" group="1" size="0.44 0.27 0.42" pos="0 -0.03 0.44" rgba="0.447 0.311 0.132 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.45 0.3 0.02" pos="0 0 0.88" rgba="0.886 0.819 0.813 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.901" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.23 1" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.18 1.09" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_2" pos="4.43 2.3 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_2_g0" type="box" group="1" size="0.39 0.27 0.42" pos="0 -0.03 0.46" rgba="0.674 0.519 0.305 1"/>
      <geom name="CounterTop_2_g1" type="box" group="1" size="0.39 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_2_g2" type="box" group="1" size="0.4 0.3 0.02" pos="0 0 0.88" rgba="0.862 0.847 0.845 1"/>
      <geom name="CounterTop_2_g3" type="box" group="1" size="0.34 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_3" pos="4.43 3.3 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_3_g0" type="box" group="1" size="0.59 0.27 0.42" pos="0 -0.03 0.46" rgba="0.803 0.626 0.479 1"/>
      <geom name="CounterTop_3_g1" type="box" group="1" size="0.59 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_3_g2" type="box" group="1" size="0.6 0.3 0.02" pos="0 0 0.88" rgba="0.595 0.565 0.488 1"/>
      <geom name="CounterTop_3_g3" type="box" group="1" size="0.54 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_0" pos="3.18 0 1.45" quat="1 0 0 0">
      <geom name="Cabinet_0_g0" type="box" group="1" size="0.7 0.17 0.33" pos="0 0 0.33" rgba="0.536 0.416 0.217 1"/>
      <geom name="Cabinet_0_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_0_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_0_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_1" pos="4.75 1.45 1.45" quat="0.70711 0 0 0.70711">
      <geom name="Cabinet_1_g0" type="box" group="1" size="0.45 0.17 0.33" pos="0 0 0.33" rgba="0.637 0.463 0.327 1"/>
      <geom name="Cabinet_1_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_1_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_1_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_2" pos="4.75 2.3 1.45" quat="0.70711 0 0 0.70711">
      <geom name="Cabinet_2_g0" type="box" group="1" size="0.4 0.17 0.33" pos="0 0 0.33" rgba="0.458 0.286 0.194 1"/>
      <geom name="Cabinet_2_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_2_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_2_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_3" pos="4.75 3.3 1.45" quat="0.70711 0 0 0.70711">
      <geom name="Cabinet_3_g0" type="box" group="1" size="0.6 0.17 0.33" pos="0 0 0.33" rgba="0.782 0.699 0.525 1"/>
      <geom name="Cabinet_3_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_3_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_3_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Shelf_0" pos="0 2.9202 1.5661" quat="0.70711 0 0 -0.70711">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.5 0.12 0.015" pos="0 0 0.015" rgba="0.776 0.645 0.525 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.42 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="0.98 4.5 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.35 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.3 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.39 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 0.27 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Toaster_0" pos="4.4511 2.2796 0.9" quat="0.72924 0 0 0.68425">
      <geom name="Toaster_0_g0" type="box" group="1" size="0.14 0.085 0.095" pos="0 0 0.1" rgba="0.185 0.193 0.228 1"/>
      <geom name="Toaster_0_g1" type="box" group="1" size="0.1 0.016 0.004" pos="0 -0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g2" type="box" group="1" size="0.1 0.016 0.004" pos="0 0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g3" type="box" group="1" size="0.012 0.02 0.03" pos="0.153 0 0.15" rgba="0.18 0.18 0.2 1"/>
      <geom name="Toaster_0_g4" type="box" group="1" size="0.12 0.07 0.005" pos="0 0 0.005" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CoffeeMachine_0" pos="3.1245 0.3667 0.9" quat="0.56104 0 0 0.82779">
      <geom name="CoffeeMachine_0_g0" type="box" group="1" size="0.12 0.14 0.015" pos="0 0 0.015" rgba="0.97 0.9 0.899 1"/>
      <geom name="CoffeeMachine_0_g1" type="box" group="1" size="0.12 0.05 0.17" pos="0 -0.09 0.17" rgba="0.97 0.9 0.899 1"/>
      <geom name="CoffeeMachine_0_g2" type="box" group="1" size="0.12 0.14 0.04" pos="0 0 0.34" rgba="0.97 0.9 0.899 1"/>
      <geom name="CoffeeMachine_0_g3" type="cylinder" group="1" size="0.06 0.07" pos="0 0.04 0.1" rgba="0.25 0.15 0.1 1"/>
      <geom name="CoffeeMachine_0_g4" type="cylinder" group="1" size="0.062 0.01" pos="0 0.04 0.17" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Microwave_0" pos="4.4083 3.4108 0.9" quat="0.7878 0 0 -0.61593">
      <geom name="Microwave_0_g0" type="box" group="1" size="0.25 0.18 0.15" pos="0 0 0.15" rgba="0.179 0.18 0.206 1"/>
      <geom name="Microwave_0_g1" type="box" group="1" size="0.15 0.004 0.1" pos="-0.05 0.182 0.15" rgba="0.07 0.07 0.08 1"/>
      <geom name="Microwave_0_g2" type="box" group="1" size="0.04 0.004 0.1" pos="0.19 0.182 0.15" rgba="0.4 0.42 0.45 1"/>
    </body>
    <body name="Bread_0" pos="2.8184 0.228 0.9" quat="0.74733 0 0 -0.66446">
      <geom name="Bread_0_g0" type="box" group="1" size="0.13 0.06 0.04" pos="0 0 0.04" rgba="0.628 0.36 0.12 1"/>
      <geom name="Bread_0_g1" type="ellipsoid" group="1" size="0.13 0.06 0.035" pos="0 0 0.075" rgba="0.628 0.36 0.12 1"/>
      <geom name="Bread_0_g2" type="box" group="1" size="0.002 0.055 0.05" pos="0.131 0 0.055" rgba="0.95 0.88 0.7 1"/>
    </body>
    <body name="Mug_0" pos="2.3178 0.362 0.8919" quat="0.15308 -0.00015 0.00182 -0.98821">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.294 0.736 0.356 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.294 0.736 0.356 1"/>
    </body>
    <body name="Apple_0" pos="4.5505 0.6885 0.9001" quat="0.93641 -0.01899 0.05129 0.34662">
      <geom name="Apple_0_g0" type="sphere" group="1" size="0.04" pos="0 0 0.04" rgba="0.531 0.759 0.23 1"/>
      <geom name="Apple_0_g1" type="cylinder" group="1" size="0.004 0.01" pos="0 0 0.085" rgba="0.35 0.22 0.1 1"/>
      <geom name="Apple_0_g2" type="ellipsoid" group="1" size="0.012 0.006 0.003" pos="0.01 0 0.088" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Spatula_0" pos="4.3443 0.6584 0.899" quat="0.60781 8e-05 6e-05 -0.79408">
      <geom name="Spatula_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.824 0.164 0.183 1"/>
      <geom name="Spatula_0_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
    <body name="Plate_0" pos="4.3843 2.937 0.9" quat="0.84214 -2e-05 3e-05 -0.53926">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.931 0.942 0.893 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.931 0.942 0.893 1"/>
    </body>
    <body name="ButterKnife_0" pos="4.2952 2.0481 0.8999" quat="0.99999 0 0.00032 -0.00531">
      <geom name="ButterKnife_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="ButterKnife_0_g1" type="box" group="1" size="0.05 0.009 0.002" pos="0.08 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Fork_0" pos="4.4443 0.1758 0.8999" quat="0.15996 -0.00025 4e-05 0.98712">
      <geom name="Fork_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fork_0_g1" type="box" group="1" size="0.03 0.012 0.002" pos="0.075 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="SaltShaker_0" pos="4.2826 1.1403 0.9" quat="0.68447 9e-05 6e-05 0.72904">
      <geom name="SaltShaker_0_g0" type="cylinder" group="1" size="0.02 0.035" pos="0 0 0.035" rgba="0.85 0.9 0.93 1"/>
      <geom name="SaltShaker_0_g1" type="cylinder" group="1" size="0.021 0.012" pos="0 0 0.08" rgba="0.68 0.7 0.73 1"/>
      <geom name="SaltShaker_0_g2" type="cylinder" group="1" size="0.017 0.025" pos="0 0 0.03" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Pot_0" pos="3.5492 0.373 0.9" quat="0.81579 3e-05 -4e-05 -0.57835">
      <geom name="Pot_0_g0" type="mesh" group="1" pos="0 0 0" mesh="pot" rgba="0.176 0.186 0.21 1"/>
      <geom name="Pot_0_g1" type="box" group="1" size="0.04 0.012 0.008" pos="0.135 0 0.12" rgba="0.18 0.18 0.2 1"/>
      <geom name="Pot_0_g2" type="box" group="1" size="0.04 0.012 0.008" pos="-0.135 0 0.12" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="DishSponge_0" pos="4.6412 1.7697 0.9" quat="0.60318 0 0 0.7976">
      <geom name="DishSponge_0_g0" type="box" group="1" size="0.05 0.035 0.012" pos="0 0 0.012" rgba="0.95 0.85 0.25 1"/>
      <geom name="DishSponge_0_g1" type="box" group="1" size="0.05 0.035 0.005" pos="0 0 0.029" rgba="0.25 0.55 0.3 1"/>
    </body>
    <body name="HousePlant_0" pos="4.5562 0.4662 0.9" quat="0.56806 -4e-05 -1e-05 -0.82299">
      <geom name="HousePlant_0_g0" type="cylinder" group="1" size="0.06 0.05" pos="0 0 0.05" rgba="0.901 0.911 0.886 1"/>
      <geom name="HousePlant_0_g1" type="sphere" group="1" size="0.09" pos="0 0 0.17" rgba="0.314 0.517 0.218 1"/>
    </body>
    <body name="CellPhone_0" pos="4.3603 0.8373 0.9" quat="0.6801 0 0 0.73312">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.06 0.07 0.065 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Cup_0" pos="4.4068 3.759 0.9" quat="0.18885 -6e-05 7e-05 -0.98201">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.193 0.216 0.17 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Potato_0" pos="4.2209 0.3818 0.8998" quat="0.86314 -6e-05 -7e-05 0.50496">
      <geom name="Potato_0_g0" type="ellipsoid" group="1" size="0.055 0.035 0.03" pos="0 0 0.03" rgba="0.68 0.52 0.32 1"/>
    </body>
    <body name="SoapBottle_0" pos="4.2791 3.7545 0.9" quat="0.99985 -1e-05 0 -0.01731">
      <geom name="SoapBottle_0_g0" type="box" group="1" size="0.04 0.025 0.07" pos="0 0 0.07" rgba="0.583 0.287 0.715 1"/>
      <geom name="SoapBottle_0_g1" type="cylinder" group="1" size="0.01 0.02" pos="0 0 0.16" rgba="0.93 0.93 0.91 1"/>
      <geom name="SoapBottle_0_g2" type="box" group="1" size="0.025 0.008 0.006" pos="0 0.01 0.18" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Kettle_0" pos="1.9422 0.3734 0.8919" quat="0.1296 0.00028 -0.0004 0.99157">
      <geom name="Kettle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="kettle" rgba="0.722 0.186 0.194 1"/>
      <geom name="Kettle_0_g1" type="sphere" group="1" size="0.015" pos="0 0 0.2" rgba="0.07 0.07 0.08 1"/>
      <geom name="Kettle_0_g2" type="box" group="1" size="0.012 0.012 0.05" pos="-0.1 0 0.12" euler="0 -0.3 0" rgba="0.07 0.07 0.08 1"/>
      <geom name="Kettle_0_g3" type="box" group="1" size="0.06 0.012 0.01" pos="0.05 0 0.22" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Apple_1" pos="4.2489 2.1368 0.9001" quat="0.99845 -0.00057 0.05469 0.01046">
      <geom name="Apple_1_g0" type="sphere" group="1" size="0.04" pos="0 0 0.04" rgba="0.541 0.727 0.165 1"/>
      <geom name="Apple_1_g1" type="cylinder" group="1" size="0.004 0.01" pos="0 0 0.085" rgba="0.35 0.22 0.1 1"/>
      <geom name="Apple_1_g2" type="ellipsoid" group="1" size="0.012 0.006 0.003" pos="0.01 0 0.088" rgba="0.2 0.5 0.15 1"/>
    </body>
  </worldbody>
</mujoco>
