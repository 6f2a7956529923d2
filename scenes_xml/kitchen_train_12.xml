<mujoco model="kitchen_train_12">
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
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bottle" file="bottle.obj"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.425 1.05 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.325 2.45 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.525 1.9 0.05" material="floor" pos="2.375 1.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.525 1.9 0.05" material="wall" pos="2.375 1.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.475 0.05 1.25" material="wall" pos="2.375 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.22 0.05 1.25" material="wall" pos="4.8 0.12 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="4.8 0.79 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="4.78 0.79 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="4.735 1.12 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="0.43 0.05 1.25" material="wall" pos="4.8 1.67 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.925 0.05 1.25" material="wall" pos="3.925 2.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.8 0.05 1.25" material="wall" pos="3.05 2.8 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.6 0.05 1.25" material="wall" pos="1.5 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="1.85 0.05 1.25" material="wall" pos="-0.05 1.75 1.25" euler="0 0 -1.5708"/>
    <body name="Fridge_0" pos="0.36 0.35 0" quat="1 0 0 0">
      <geom name="Fridge_0_g0" type="box" group="1" size="0.36 0.34 0.85701" pos="0 0 0.85701" rgba="0.853 0.838 0.824 1"/>
      <geom name="Fridge_0_g1" type="box" group="1" size="0.35 0.004 0.006" pos="0 0.342 1.0627" rgba="0.18 0.18 0.2 1"/>
      <geom name="Fridge_0_g2" type="box" group="1" size="0.012 0.02 0.22" pos="0.29 0.36 1.37122" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fridge_0_g3" type="box" group="1" size="0.012 0.02 0.16" pos="0.29 0.36 0.77131" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_0" pos="1.22 0.32 0" quat="1 0 0 0">
      <geom name="CounterTop_0_g0" type="box" group="1" size="0.49 0.27 0.42" pos="0 -0.03 0.46" rgba="0.67 0.502 0.359 1"/>
      <geom name="CounterTop_0_g1" type="box" group="1" size="0.49 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_0_g2" type="box" group="1" size="0.5 0.3 0.02" pos="0 0 0.88" rgba="0.308 0.325 0.305 1"/>
      <geom name="CounterTop_0_g3" type="box" group="1" size="0.44 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Sink_0" pos="4.25 1.69 0" quat="0 0 0 -1">
      <geom name="Sink_0_g0" type="box" group="1" size="0.44 0.27 0.42" pos="0 -0.03 0.44" rgba="0.583 0.404 0.22 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.45 0.3 0.02" pos="0 0 0.88" rgba="0.632 0.607 0.484 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.901" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.23 1" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.18 1.09" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_1" pos="2.68 2.6 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_1_g0" type="box" group="1" size="0.59 0.27 0.42" pos="0 -0.03 0.46" rgba="0.458 0.29 0.174 1"/>
      <geom name="CounterTop_1_g1" type="box" group="1" size="0.59 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_1_g2" type="box" group="1" size="0.6 0.3 0.02" pos="0 0 0.88" rgba="0.33 0.318 0.37 1"/>
      <geom name="CounterTop_1_g3" type="box" group="1" size="0.54 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_2" pos="1.65 3.18 0" quat="0 0 0 -1">
      <geom name="CounterTop_2_g0" type="box" group="1" size="0.69 0.27 0.42" pos="0 -0.03 0.46" rgba="0.542 0.402 0.233 1"/>
      <geom name="CounterTop_2_g1" type="box" group="1" size="0.69 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_2_g2" type="box" group="1" size="0.7 0.3 0.02" pos="0 0 0.88" rgba="0.637 0.54 0.556 1"/>
      <geom name="CounterTop_2_g3" type="box" group="1" size="0.64 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="StoveBurner_0" pos="0.57 3.19 0" quat="0 0 0 -1">
      <geom name="StoveBurner_0_g0" type="box" group="1" size="0.38 0.3 0.44" pos="0 0 0.44" rgba="0.188 0.182 0.198 1"/>
      <geom name="StoveBurner_0_g1" type="box" group="1" size="0.32 0.005 0.18" pos="0 0.304 0.45" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g2" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g3" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g4" type="cylinder" group="1" size="0.085 0.006" pos="0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g5" type="cylinder" group="1" size="0.085 0.006" pos="0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Cabinet_0" pos="1.22 0 1.45" quat="1 0 0 0">
      <geom name="Cabinet_0_g0" type="box" group="1" size="0.5 0.17 0.33" pos="0 0 0.33" rgba="0.767 0.651 0.507 1"/>
      <geom name="Cabinet_0_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_0_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_0_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_1" pos="1.65 3.5 1.45" quat="0 0 0 -1">
      <geom name="Cabinet_1_g0" type="box" group="1" size="0.7 0.17 0.33" pos="0 0 0.33" rgba="0.663 0.477 0.305 1"/>
      <geom name="Cabinet_1_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_1_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_1_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Shelf_0" pos="2.5421 3.5 1.313" quat="0 0 0 -1">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.563 0.37 0.257 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="2.51 0 0.95" quat="1 0 0 0">
      <geom name="Window_0_g0" type="box" group="1" size="0.45 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.4 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.49 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="0 0.89 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_1_g0" type="box" group="1" size="0.36 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.31 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.4 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="4.75 1.44 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Toaster_0" pos="2.704 2.9822 0.9" quat="0.93423 0 0 0.35668">
      <geom name="Toaster_0_g0" type="box" group="1" size="0.14 0.085 0.095" pos="0 0 0.1" rgba="0.708 0.728 0.717 1"/>
      <geom name="Toaster_0_g1" type="box" group="1" size="0.1 0.016 0.004" pos="0 -0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g2" type="box" group="1" size="0.1 0.016 0.004" pos="0 0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g3" type="box" group="1" size="0.012 0.02 0.03" pos="0.153 0 0.15" rgba="0.18 0.18 0.2 1"/>
      <geom name="Toaster_0_g4" type="box" group="1" size="0.12 0.07 0.005" pos="0 0 0.005" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CoffeeMachine_0" pos="1.3457 3.1847 0.9" quat="0.97017 -1e-05 0 0.24242">
      <geom name="CoffeeMachine_0_g0" type="box" group="1" size="0.12 0.14 0.015" pos="0 0 0.015" rgba="0.036 0.04 0.083 1"/>
      <geom name="CoffeeMachine_0_g1" type="box" group="1" size="0.12 0.05 0.17" pos="0 -0.09 0.17" rgba="0.036 0.04 0.083 1"/>
      <geom name="CoffeeMachine_0_g2" type="box" group="1" size="0.12 0.14 0.04" pos="0 0 0.34" rgba="0.036 0.04 0.083 1"/>
      <geom name="CoffeeMachine_0_g3" type="cylinder" group="1" size="0.06 0.07" pos="0 0.04 0.1" rgba="0.25 0.15 0.1 1"/>
      <geom name="CoffeeMachine_0_g4" type="cylinder" group="1" size="0.062 0.01" pos="0 0.04 0.17" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Microwave_0" pos="1.0877 0.3075 0.9" quat="0.06879 0 0 -0.99763">
      <geom name="Microwave_0_g0" type="box" group="1" size="0.25 0.18 0.15" pos="0 0 0.15" rgba="0.18 0.186 0.205 1"/>
      <geom name="Microwave_0_g1" type="box" group="1" size="0.15 0.004 0.1" pos="-0.05 0.182 0.15" rgba="0.07 0.07 0.08 1"/>
      <geom name="Microwave_0_g2" type="box" group="1" size="0.04 0.004 0.1" pos="0.19 0.182 0.15" rgba="0.4 0.42 0.45 1"/>
    </body>
    <body name="Bread_0" pos="2.2446 3.1738 0.9" quat="0.69596 0 0 0.71808">
      <geom name="Bread_0_g0" type="box" group="1" size="0.13 0.06 0.04" pos="0 0 0.04" rgba="0.683 0.478 0.224 1"/>
      <geom name="Bread_0_g1" type="ellipsoid" group="1" size="0.13 0.06 0.035" pos="0 0 0.075" rgba="0.683 0.478 0.224 1"/>
      <geom name="Bread_0_g2" type="box" group="1" size="0.002 0.055 0.05" pos="0.131 0 0.055" rgba="0.95 0.88 0.7 1"/>
    </body>
    <body name="Mug_0" pos="1.6346 3.0705 0.9" quat="0.50801 -0.00014 0.00012 0.86135">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.316 0.672 0.325 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.316 0.672 0.325 1"/>
    </body>
    <body name="Apple_0" pos="3.9283 1.6875 0.9001" quat="0.71446 0.03821 0.03913 -0.69754">
      <geom name="Apple_0_g0" type="sphere" group="1" size="0.04" pos="0 0 0.04" rgba="0.546 0.736 0.22 1"/>
      <geom name="Apple_0_g1" type="cylinder" group="1" size="0.004 0.01" pos="0 0 0.085" rgba="0.35 0.22 0.1 1"/>
      <geom name="Apple_0_g2" type="ellipsoid" group="1" size="0.012 0.006 0.003" pos="0.01 0 0.088" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Spatula_0" pos="2.6121 2.5692 0.899" quat="0.95187 -3e-05 0.0001 0.30651">
      <geom name="Spatula_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.793 0.207 0.237 1"/>
      <geom name="Spatula_0_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
    <body name="Bowl_0" pos="2.8116 2.3307 0.9" quat="0.57828 -7e-05 -0.00012 -0.81584">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.315 0.685 0.34 1"/>
    </body>
    <body name="SaltShaker_0" pos="3.8788 1.5675 0.9" quat="0.99118 0 0 -0.13255">
      <geom name="SaltShaker_0_g0" type="cylinder" group="1" size="0.02 0.035" pos="0 0 0.035" rgba="0.85 0.9 0.93 1"/>
      <geom name="SaltShaker_0_g1" type="cylinder" group="1" size="0.021 0.012" pos="0 0 0.08" rgba="0.68 0.7 0.73 1"/>
      <geom name="SaltShaker_0_g2" type="cylinder" group="1" size="0.017 0.025" pos="0 0 0.03" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="CellPhone_0" pos="0.5698 3.2896 0.88" quat="0.99387 0 0 0.11059">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.161 0.158 0.239 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Ladle_0" pos="1.948 3.297 0.8994" quat="0.07706 -0.00196 -0.00044 -0.99702">
      <geom name="Ladle_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.832 0.184 0.237 1"/>
      <geom name="Ladle_0_g1" type="cylinder" group="1" size="0.04 0.02" pos="0.16 0 0.02" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="ButterKnife_0" pos="2.6076 3.4769 1.3429" quat="0.99953 -1e-05 0.00031 0.03051">
      <geom name="ButterKnife_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="ButterKnife_0_g1" type="box" group="1" size="0.05 0.009 0.002" pos="0.08 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Knife_0" pos="1.544 0.3521 0.8999" quat="0.82401 0.00016 0.00023 -0.56658">
      <geom name="Knife_0_g0" type="box" group="1" size="0.06 0.008 0.006" pos="-0.02 0 0.006" rgba="0.07 0.07 0.08 1"/>
      <geom name="Knife_0_g1" type="box" group="1" size="0.07 0.013 0.002" pos="0.1 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="PepperShaker_0" pos="1.9185 3.0333 0.9" quat="0.62035 -0.00012 7e-05 -0.78433">
      <geom name="PepperShaker_0_g0" type="cylinder" group="1" size="0.02 0.035" pos="0 0 0.035" rgba="0.85 0.9 0.93 1"/>
      <geom name="PepperShaker_0_g1" type="cylinder" group="1" size="0.021 0.012" pos="0 0 0.08" rgba="0.68 0.7 0.73 1"/>
      <geom name="PepperShaker_0_g2" type="cylinder" group="1" size="0.017 0.025" pos="0 0 0.03" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Bottle_0" pos="1.6662 3.3335 0.9" quat="0.84919 0.00028 -3e-05 0.52809">
      <geom name="Bottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bottle" rgba="0.471 0.717 0.812 1"/>
      <geom name="Bottle_0_g1" type="cylinder" group="1" size="0.013 0.012" pos="0 0 0.25" rgba="0.327 0.715 0.338 1"/>
    </body>
    <body name="PaperTowelRoll_0" pos="0.7509 3.2611 0.892" quat="0.95764 7e-05 -1e-05 0.28796">
      <geom name="PaperTowelRoll_0_g0" type="cylinder" group="1" size="0.06 0.11" pos="0 0 0.11" rgba="0.93 0.93 0.91 1"/>
      <geom name="PaperTowelRoll_0_g1" type="cylinder" group="1" size="0.02 0.111" pos="0 0 0.111" rgba="0.6 0.5 0.38 1"/>
      <geom name="PaperTowelRoll_0_g2" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="SoapBottle_0" pos="0.3696 3.1773 0.888" quat="0.50178 -0.08673 0.05151 0.85909">
      <geom name="SoapBottle_0_g0" type="box" group="1" size="0.04 0.025 0.07" pos="0 0 0.07" rgba="0.594 0.266 0.714 1"/>
      <geom name="SoapBottle_0_g1" type="cylinder" group="1" size="0.01 0.02" pos="0 0 0.16" rgba="0.93 0.93 0.91 1"/>
      <geom name="SoapBottle_0_g2" type="box" group="1" size="0.025 0.008 0.006" pos="0 0.01 0.18" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Tomato_0" pos="1.6243 0.0972 0.8998" quat="0.99661 0.00012 -1e-05 0.08229">
      <geom name="Tomato_0_g0" type="ellipsoid" group="1" size="0.038 0.038 0.032" pos="0 0 0.032" rgba="0.85 0.12 0.08 1"/>
      <geom name="Tomato_0_g1" type="cylinder" group="1" size="0.01 0.003" pos="0 0 0.064" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Cup_0" pos="4.6062 1.6792 0.9" quat="0.47855 -7e-05 1e-05 -0.87806">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.875 0.509 0.112 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
  </worldbody>
</mujoco>
