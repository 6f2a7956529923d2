<mujoco model="kitchen_test_04">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="floor" rgba="0.9 0.88 0.84 1"/>
    <material name="wall" rgba="0.88 0.82 0.84 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bottle" file="bottle.obj"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.125 1.2 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.625 2.8 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.025 2.15 0.05" material="floor" pos="1.875 2 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.025 2.15 0.05" material="wall" pos="1.875 2 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="0.565 0.05 1.25" material="wall" pos="3.8 0.465 1.25" euler="0 0 1.5708"/>
    <geom name="shell_lintel1_0" type="box" size="0.45 0.05 0.225" material="wall" pos="3.8 1.48 2.275" euler="0 0 1.5708"/>
    <geom name="shell_door1_0" type="box" size="0.45 0.02 1.025" material="door" pos="3.78 1.48 1.025" euler="0 0 1.5708"/>
    <geom name="shell_handle1_0" type="box" size="0.06 0.02 0.012" pos="3.735 1.81 1" euler="0 0 1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall1_1" type="box" size="1.085 0.05 1.25" material="wall" pos="3.8 3.015 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 4.05 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="2.1 0.05 1.25" material="wall" pos="-0.05 2 1.25" euler="0 0 -1.5708"/>
    <body name="Fridge_0" pos="3.4 0.36 0" quat="0.70711 0 0 0.70711">
      <geom name="Fridge_0_g0" type="box" group="1" size="0.36 0.34 0.8822" pos="0 0 0.8822" rgba="0.948 0.931 0.917 1"/>
      <geom name="Fridge_0_g1" type="box" group="1" size="0.35 0.004 0.006" pos="0 0.342 1.09393" rgba="0.18 0.18 0.2 1"/>
      <geom name="Fridge_0_g2" type="box" group="1" size="0.012 0.02 0.22" pos="0.29 0.36 1.41153" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fridge_0_g3" type="box" group="1" size="0.012 0.02 0.16" pos="0.29 0.36 0.79398" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Sink_0" pos="3.44 2.52 0" quat="0.70711 0 0 0.70711">
      <geom name="Sink_0_g0" type="box" group="1" size="0.44 0.27 0.42" pos="0 -0.03 0.44" rgba="0.671 0.535 0.329 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.45 0.3 0.02" pos="0 0 0.88" rgba="0.652 0.583 0.485 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.901" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.23 1" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.18 1.09" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_0" pos="3.43 3.47 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_0_g0" type="box" group="1" size="0.49 0.27 0.42" pos="0 -0.03 0.46" rgba="0.651 0.531 0.307 1"/>
      <geom name="CounterTop_0_g1" type="box" group="1" size="0.49 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_0_g2" type="box" group="1" size="0.5 0.3 0.02" pos="0 0 0.88" rgba="0.961 0.939 0.894 1"/>
      <geom name="CounterTop_0_g3" type="box" group="1" size="0.44 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_1" pos="2.4 3.68 0" quat="0 0 0 -1">
      <geom name="CounterTop_1_g0" type="box" group="1" size="0.69 0.27 0.42" pos="0 -0.03 0.46" rgba="0.816 0.627 0.497 1"/>
      <geom name="CounterTop_1_g1" type="box" group="1" size="0.69 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_1_g2" type="box" group="1" size="0.7 0.3 0.02" pos="0 0 0.88" rgba="0.334 0.277 0.366 1"/>
      <geom name="CounterTop_1_g3" type="box" group="1" size="0.64 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="StoveBurner_0" pos="1.32 3.69 0" quat="0 0 0 -1">
      <geom name="StoveBurner_0_g0" type="box" group="1" size="0.38 0.3 0.44" pos="0 0 0.44" rgba="0.183 0.164 0.188 1"/>
      <geom name="StoveBurner_0_g1" type="box" group="1" size="0.32 0.005 0.18" pos="0 0.304 0.45" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g2" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g3" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g4" type="cylinder" group="1" size="0.085 0.006" pos="0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g5" type="cylinder" group="1" size="0.085 0.006" pos="0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Cabinet_0" pos="3.75 2.52 1.45" quat="0.70711 0 0 0.70711">
      <geom name="Cabinet_0_g0" type="box" group="1" size="0.45 0.17 0.33" pos="0 0 0.33" rgba="0.568 0.36 0.185 1"/>
      <geom name="Cabinet_0_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_0_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_0_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_1" pos="2.4 4 1.45" quat="0 0 0 -1">
      <geom name="Cabinet_1_g0" type="box" group="1" size="0.7 0.17 0.33" pos="0 0 0.33" rgba="0.579 0.41 0.22 1"/>
      <geom name="Cabinet_1_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_1_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_1_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="DiningTable_0" pos="1.4823 1.434 0" quat="0.70711 0 0 0.70711">
      <geom name="DiningTable_0_g0" type="box" group="1" size="0.704 0.412 0.025" pos="0 0 0.725" rgba="0.428 0.276 0.181 1"/>
      <geom name="DiningTable_0_g1" type="box" group="1" size="0.025 0.025 0.35" pos="-0.644 -0.352 0.35" rgba="0.428 0.276 0.181 1"/>
      <geom name="DiningTable_0_g2" type="box" group="1" size="0.025 0.025 0.35" pos="-0.644 0.352 0.35" rgba="0.428 0.276 0.181 1"/>
      <geom name="DiningTable_0_g3" type="box" group="1" size="0.025 0.025 0.35" pos="0.644 -0.352 0.35" rgba="0.428 0.276 0.181 1"/>
      <geom name="DiningTable_0_g4" type="box" group="1" size="0.025 0.025 0.35" pos="0.644 0.352 0.35" rgba="0.428 0.276 0.181 1"/>
    </body>
    <body name="Chair_0" pos="1.4823 0.49 0" quat="1 0 0 0">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.386 0.25 0.196 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.386 0.25 0.196 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.386 0.25 0.196 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.386 0.25 0.196 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.386 0.25 0.196 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.386 0.25 0.196 1"/>
    </body>
    <body name="Chair_1" pos="2.1343 1.434 0" quat="0.70711 0 0 0.70711">
      <geom name="Chair_1_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.384 0.257 0.171 1"/>
      <geom name="Chair_1_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.384 0.257 0.171 1"/>
      <geom name="Chair_1_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.384 0.257 0.171 1"/>
      <geom name="Chair_1_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.384 0.257 0.171 1"/>
      <geom name="Chair_1_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.384 0.257 0.171 1"/>
      <geom name="Chair_1_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.384 0.257 0.171 1"/>
    </body>
    <body name="Window_0" pos="0 1.09 0.95" quat="0.70711 0 0 -0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.61 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.56 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.65 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Window_1" pos="1.11 0 0.95" quat="1 0 0 0">
      <geom name="Window_1_g0" type="box" group="1" size="0.68 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g1" type="box" group="1" size="0.63 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_1_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_1_g3" type="box" group="1" size="0.72 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.75 0.83 1.1" quat="0.70711 0 0 0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Toaster_0" pos="2.5937 3.6927 0.9" quat="0.387 0 0 -0.92208">
      <geom name="Toaster_0_g0" type="box" group="1" size="0.14 0.085 0.095" pos="0 0 0.1" rgba="0.686 0.728 0.751 1"/>
      <geom name="Toaster_0_g1" type="box" group="1" size="0.1 0.016 0.004" pos="0 -0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g2" type="box" group="1" size="0.1 0.016 0.004" pos="0 0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g3" type="box" group="1" size="0.012 0.02 0.03" pos="0.153 0 0.15" rgba="0.18 0.18 0.2 1"/>
      <geom name="Toaster_0_g4" type="box" group="1" size="0.12 0.07 0.005" pos="0 0 0.005" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CoffeeMachine_0" pos="3.3455 3.5267 0.9" quat="0.17237 0 1e-05 -0.98503">
      <geom name="CoffeeMachine_0_g0" type="box" group="1" size="0.12 0.14 0.015" pos="0 0 0.015" rgba="0.204 0.164 0.171 1"/>
      <geom name="CoffeeMachine_0_g1" type="box" group="1" size="0.12 0.05 0.17" pos="0 -0.09 0.17" rgba="0.204 0.164 0.171 1"/>
      <geom name="CoffeeMachine_0_g2" type="box" group="1" size="0.12 0.14 0.04" pos="0 0 0.34" rgba="0.204 0.164 0.171 1"/>
      <geom name="CoffeeMachine_0_g3" type="cylinder" group="1" size="0.06 0.07" pos="0 0.04 0.1" rgba="0.25 0.15 0.1 1"/>
      <geom name="CoffeeMachine_0_g4" type="cylinder" group="1" size="0.062 0.01" pos="0 0.04 0.17" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Microwave_0" pos="2.1862 3.6807 0.9" quat="0.71874 0 0 -0.69528">
      <geom name="Microwave_0_g0" type="box" group="1" size="0.25 0.18 0.15" pos="0 0 0.15" rgba="0.674 0.715 0.726 1"/>
      <geom name="Microwave_0_g1" type="box" group="1" size="0.15 0.004 0.1" pos="-0.05 0.182 0.15" rgba="0.07 0.07 0.08 1"/>
      <geom name="Microwave_0_g2" type="box" group="1" size="0.04 0.004 0.1" pos="0.19 0.182 0.15" rgba="0.4 0.42 0.45 1"/>
    </body>
    <body name="Bread_0" pos="1.2496 1.611 0.75" quat="0.88741 0 0 0.46097">
      <geom name="Bread_0_g0" type="box" group="1" size="0.13 0.06 0.04" pos="0 0 0.04" rgba="0.581 0.375 0.137 1"/>
      <geom name="Bread_0_g1" type="ellipsoid" group="1" size="0.13 0.06 0.035" pos="0 0 0.075" rgba="0.581 0.375 0.137 1"/>
      <geom name="Bread_0_g2" type="box" group="1" size="0.002 0.055 0.05" pos="0.131 0 0.055" rgba="0.95 0.88 0.7 1"/>
    </body>
    <body name="Mug_0" pos="1.5043 1.0196 0.75" quat="0.5188 -0.00012 0 0.8549">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.595 0.325 0.696 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.595 0.325 0.696 1"/>
    </body>
    <body name="Apple_0" pos="1.6896 1.6443 0.7501" quat="0.43749 0.04916 0.02396 -0.89756">
      <geom name="Apple_0_g0" type="sphere" group="1" size="0.04" pos="0 0 0.04" rgba="0.845 0.308 0.117 1"/>
      <geom name="Apple_0_g1" type="cylinder" group="1" size="0.004 0.01" pos="0 0 0.085" rgba="0.35 0.22 0.1 1"/>
      <geom name="Apple_0_g2" type="ellipsoid" group="1" size="0.012 0.006 0.003" pos="0.01 0 0.088" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Spatula_0" pos="1.4553 3.7163 0.879" quat="0.16436 -0.0001 2e-05 0.9864">
      <geom name="Spatula_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.546 0.4 0.195 1"/>
      <geom name="Spatula_0_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
    <body name="Fork_0" pos="1.1773 1.2483 0.7499" quat="0.93755 -9e-05 0.00024 0.34785">
      <geom name="Fork_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fork_0_g1" type="box" group="1" size="0.03 0.012 0.002" pos="0.075 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Bowl_0" pos="1.8588 3.7115 0.9" quat="0.99223 7e-05 -0.00011 0.12443">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.227 0.518 0.831 1"/>
    </body>
    <body name="DishSponge_0" pos="1.2253 1.8826 0.75" quat="0.48941 0 0 0.87205">
      <geom name="DishSponge_0_g0" type="box" group="1" size="0.05 0.035 0.012" pos="0 0 0.012" rgba="0.95 0.85 0.25 1"/>
      <geom name="DishSponge_0_g1" type="box" group="1" size="0.05 0.035 0.005" pos="0 0 0.029" rgba="0.25 0.55 0.3 1"/>
    </body>
    <body name="Potato_0" pos="1.4646 3.5191 0.8918" quat="0.99885 0.00264 -0.00055 0.04782">
      <geom name="Potato_0_g0" type="ellipsoid" group="1" size="0.055 0.035 0.03" pos="0 0 0.03" rgba="0.68 0.52 0.32 1"/>
    </body>
    <body name="Bottle_0" pos="1.3902 1.2737 0.75" quat="0.94825 0.00016 -0.00023 -0.31754">
      <geom name="Bottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bottle" rgba="0.891 0.946 0.912 1"/>
      <geom name="Bottle_0_g1" type="cylinder" group="1" size="0.013 0.012" pos="0 0 0.25" rgba="0.274 0.678 0.32 1"/>
    </body>
    <body name="Tomato_0" pos="1.4462 1.7545 0.7498" quat="0.97989 0.00145 -0.00125 0.19953">
      <geom name="Tomato_0_g0" type="ellipsoid" group="1" size="0.038 0.038 0.032" pos="0 0 0.032" rgba="0.85 0.12 0.08 1"/>
      <geom name="Tomato_0_g1" type="cylinder" group="1" size="0.01 0.003" pos="0 0 0.064" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="SoapBottle_0" pos="1.1241 3.5477 0.892" quat="0.96959 -1e-05 0 0.24473">
      <geom name="SoapBottle_0_g0" type="box" group="1" size="0.04 0.025 0.07" pos="0 0 0.07" rgba="0.964 0.783 0.197 1"/>
      <geom name="SoapBottle_0_g1" type="cylinder" group="1" size="0.01 0.02" pos="0 0 0.16" rgba="0.93 0.93 0.91 1"/>
      <geom name="SoapBottle_0_g2" type="box" group="1" size="0.025 0.008 0.006" pos="0 0.01 0.18" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="ButterKnife_0" pos="1.1346 3.715 0.8864" quat="0.13151 -0.06576 0.43895 -0.8864">
      <geom name="ButterKnife_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="ButterKnife_0_g1" type="box" group="1" size="0.05 0.009 0.002" pos="0.08 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Egg_0" pos="1.6377 2.0424 0.7498" quat="0.90082 -0.00067 0.00039 -0.43418">
      <geom name="Egg_0_g0" type="ellipsoid" group="1" size="0.03 0.022 0.022" pos="0 0 0.022" rgba="0.95 0.9 0.8 1"/>
    </body>
    <body name="SaltShaker_0" pos="1.7383 0.8979 0.75" quat="0.27996 0 0 0.96001">
      <geom name="SaltShaker_0_g0" type="cylinder" group="1" size="0.02 0.035" pos="0 0 0.035" rgba="0.85 0.9 0.93 1"/>
      <geom name="SaltShaker_0_g1" type="cylinder" group="1" size="0.021 0.012" pos="0 0 0.08" rgba="0.68 0.7 0.73 1"/>
      <geom name="SaltShaker_0_g2" type="cylinder" group="1" size="0.017 0.025" pos="0 0 0.03" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Bread_1" pos="1.2344 0.9393 0.75" quat="0.9998 0 0 0.02007">
      <geom name="Bread_1_g0" type="box" group="1" size="0.13 0.06 0.04" pos="0 0 0.04" rgba="0.746 0.476 0.161 1"/>
      <geom name="Bread_1_g1" type="ellipsoid" group="1" size="0.13 0.06 0.035" pos="0 0 0.075" rgba="0.746 0.476 0.161 1"/>
      <geom name="Bread_1_g2" type="box" group="1" size="0.002 0.055 0.05" pos="0.131 0 0.055" rgba="0.95 0.88 0.7 1"/>
    </body>
  </worldbody>
</mujoco>
