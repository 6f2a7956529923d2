<mujoco model="kitchen_train_00">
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
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="pot" file="pot.obj"/>
    <mesh name="wine_bottle" file="wine_bottle.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.125 1.05 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="2.625 2.45 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.025 1.9 0.05" material="floor" pos="1.875 1.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.025 1.9 0.05" material="wall" pos="1.875 1.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.975 0.05 1.25" material="wall" pos="1.875 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.85 0.05 1.25" material="wall" pos="3.8 1.75 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="1.135 0.05 1.25" material="wall" pos="2.715 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_lintel2_0" type="box" size="0.45 0.05 0.225" material="wall" pos="1.13 3.55 2.275" euler="0 0 -3.14159"/>
    <geom name="shell_door2_0" type="box" size="0.45 0.02 1.025" material="door" pos="1.13 3.53 1.025" euler="0 0 -3.14159"/>
    <geom name="shell_handle2_0" type="box" size="0.06 0.02 0.012" pos="0.8 3.485 1" euler="0 0 -3.14159" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall2_1" type="box" size="0.39 0.05 1.25" material="wall" pos="0.29 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.85 0.05 1.25" material="wall" pos="-0.05 1.75 1.25" euler="0 0 -1.5708"/>
    <body name="CounterTop_0" pos="0.6 0.32 0" quat="1 0 0 0">
      <geom name="CounterTop_0_g0" type="box" group="1" size="0.59 0.27 0.42" pos="0 -0.03 0.46" rgba="0.779 0.63 0.492 1"/>
      <geom name="CounterTop_0_g1" type="box" group="1" size="0.59 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_0_g2" type="box" group="1" size="0.6 0.3 0.02" pos="0 0 0.88" rgba="0.271 0.335 0.333 1"/>
      <geom name="CounterTop_0_g3" type="box" group="1" size="0.54 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Sink_0" pos="1.65 0.31 0" quat="1 0 0 0">
      <geom name="Sink_0_g0" type="box" group="1" size="0.44 0.27 0.42" pos="0 -0.03 0.44" rgba="0.449 0.277 0.188 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.45 0.3 0.02" pos="0 0 0.88" rgba="0.958 0.949 0.964 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.901" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.23 1" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.18 1.09" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="StoveBurner_0" pos="2.48 0.31 0" quat="1 0 0 0">
      <geom name="StoveBurner_0_g0" type="box" group="1" size="0.38 0.3 0.44" pos="0 0 0.44" rgba="0.189 0.183 0.18 1"/>
      <geom name="StoveBurner_0_g1" type="box" group="1" size="0.32 0.005 0.18" pos="0 0.304 0.45" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g2" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g3" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g4" type="cylinder" group="1" size="0.085 0.006" pos="0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g5" type="cylinder" group="1" size="0.085 0.006" pos="0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CounterTop_1" pos="3.26 0.32 0" quat="1 0 0 0">
      <geom name="CounterTop_1_g0" type="box" group="1" size="0.39 0.27 0.42" pos="0 -0.03 0.46" rgba="0.557 0.349 0.224 1"/>
      <geom name="CounterTop_1_g1" type="box" group="1" size="0.39 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_1_g2" type="box" group="1" size="0.4 0.3 0.02" pos="0 0 0.88" rgba="0.927 0.957 0.918 1"/>
      <geom name="CounterTop_1_g3" type="box" group="1" size="0.34 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Fridge_0" pos="3.4 1.01 0" quat="0.70711 0 0 0.70711">
      <geom name="Fridge_0_g0" type="box" group="1" size="0.36 0.34 0.89226" pos="0 0 0.89226" rgba="0.849 0.868 0.823 1"/>
      <geom name="Fridge_0_g1" type="box" group="1" size="0.35 0.004 0.006" pos="0 0.342 1.10641" rgba="0.18 0.18 0.2 1"/>
      <geom name="Fridge_0_g2" type="box" group="1" size="0.012 0.02 0.22" pos="0.29 0.36 1.42762" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fridge_0_g3" type="box" group="1" size="0.012 0.02 0.16" pos="0.29 0.36 0.80304" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_0" pos="1.65 0 1.45" quat="1 0 0 0">
      <geom name="Cabinet_0_g0" type="box" group="1" size="0.45 0.17 0.33" pos="0 0 0.33" rgba="0.751 0.648 0.493 1"/>
      <geom name="Cabinet_0_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_0_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_0_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="DiningTable_0" pos="2.6124 2.781 0" quat="0 0 0 1">
      <geom name="DiningTable_0_g0" type="box" group="1" size="0.642 0.412 0.025" pos="0 0 0.725" rgba="0.422 0.248 0.17 1"/>
      <geom name="DiningTable_0_g1" type="box" group="1" size="0.025 0.025 0.35" pos="-0.582 -0.352 0.35" rgba="0.422 0.248 0.17 1"/>
      <geom name="DiningTable_0_g2" type="box" group="1" size="0.025 0.025 0.35" pos="-0.582 0.352 0.35" rgba="0.422 0.248 0.17 1"/>
      <geom name="DiningTable_0_g3" type="box" group="1" size="0.025 0.025 0.35" pos="0.582 -0.352 0.35" rgba="0.422 0.248 0.17 1"/>
      <geom name="DiningTable_0_g4" type="box" group="1" size="0.025 0.025 0.35" pos="0.582 0.352 0.35" rgba="0.422 0.248 0.17 1"/>
    </body>
    <body name="Chair_0" pos="3.4944 2.781 0" quat="0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.772 0.622 0.484 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.772 0.622 0.484 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.772 0.622 0.484 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.772 0.622 0.484 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.772 0.622 0.484 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.772 0.622 0.484 1"/>
    </body>
    <body name="Shelf_0" pos="2.7878 0 1.4815" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.514 0.382 0.239 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="3.75 2.2 0.95" quat="0.70711 0 0 0.70711">
      <geom name="Window_0_g0" type="box" group="1" size="0.63 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.58 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.67 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0.48 3.5 1.1" quat="0 0 0 -1">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Toaster_0" pos="0.6001 0.32 0.9" quat="0.34135 0 0 0.93994">
      <geom name="Toaster_0_g0" type="box" group="1" size="0.14 0.085 0.095" pos="0 0 0.1" rgba="0.179 0.192 0.221 1"/>
      <geom name="Toaster_0_g1" type="box" group="1" size="0.1 0.016 0.004" pos="0 -0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g2" type="box" group="1" size="0.1 0.016 0.004" pos="0 0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g3" type="box" group="1" size="0.012 0.02 0.03" pos="0.153 0 0.15" rgba="0.18 0.18 0.2 1"/>
      <geom name="Toaster_0_g4" type="box" group="1" size="0.12 0.07 0.005" pos="0 0 0.005" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CoffeeMachine_0" pos="3.2571 0.2455 0.9" quat="0.75308 0 0 -0.65793">
      <geom name="CoffeeMachine_0_g0" type="box" group="1" size="0.12 0.14 0.015" pos="0 0 0.015" rgba="0.083 0.086 0.088 1"/>
      <geom name="CoffeeMachine_0_g1" type="box" group="1" size="0.12 0.05 0.17" pos="0 -0.09 0.17" rgba="0.083 0.086 0.088 1"/>
      <geom name="CoffeeMachine_0_g2" type="box" group="1" size="0.12 0.14 0.04" pos="0 0 0.34" rgba="0.083 0.086 0.088 1"/>
      <geom name="CoffeeMachine_0_g3" type="cylinder" group="1" size="0.06 0.07" pos="0 0.04 0.1" rgba="0.25 0.15 0.1 1"/>
      <geom name="CoffeeMachine_0_g4" type="cylinder" group="1" size="0.062 0.01" pos="0 0.04 0.17" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Microwave_0" pos="2.8851 2.8171 0.75" quat="0.80323 0 0 -0.59566">
      <geom name="Microwave_0_g0" type="box" group="1" size="0.25 0.18 0.15" pos="0 0 0.15" rgba="0.688 0.692 0.716 1"/>
      <geom name="Microwave_0_g1" type="box" group="1" size="0.15 0.004 0.1" pos="-0.05 0.182 0.15" rgba="0.07 0.07 0.08 1"/>
      <geom name="Microwave_0_g2" type="box" group="1" size="0.04 0.004 0.1" pos="0.19 0.182 0.15" rgba="0.4 0.42 0.45 1"/>
    </body>
    <body name="Bread_0" pos="2.2909 0.3116 0.892" quat="0.99836 0 -2e-05 -0.05732">
      <geom name="Bread_0_g0" type="box" group="1" size="0.13 0.06 0.04" pos="0 0 0.04" rgba="0.606 0.383 0.136 1"/>
      <geom name="Bread_0_g1" type="ellipsoid" group="1" size="0.13 0.06 0.035" pos="0 0 0.075" rgba="0.606 0.383 0.136 1"/>
      <geom name="Bread_0_g2" type="box" group="1" size="0.002 0.055 0.05" pos="0.131 0 0.055" rgba="0.95 0.88 0.7 1"/>
    </body>
    <body name="Mug_0" pos="2.3857 2.7623 0.75" quat="0.8269 -0.00014 0.0001 0.56235">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.827 0.215 0.237 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.827 0.215 0.237 1"/>
    </body>
    <body name="Apple_0" pos="1.9598 0.1663 0.9001" quat="0.98283 0.00965 0.05383 -0.17625">
      <geom name="Apple_0_g0" type="sphere" group="1" size="0.04" pos="0 0 0.04" rgba="0.548 0.755 0.179 1"/>
      <geom name="Apple_0_g1" type="cylinder" group="1" size="0.004 0.01" pos="0 0 0.085" rgba="0.35 0.22 0.1 1"/>
      <geom name="Apple_0_g2" type="ellipsoid" group="1" size="0.012 0.006 0.003" pos="0.01 0 0.088" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Spatula_0" pos="1.3399 0.262 0.899" quat="0.57837 8e-05 6e-05 -0.81577">
      <geom name="Spatula_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.772 0.165 0.24 1"/>
      <geom name="Spatula_0_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
    <body name="Tomato_0" pos="2.3913 2.5633 0.7498" quat="0.40585 2e-05 2e-05 -0.91394">
      <geom name="Tomato_0_g0" type="ellipsoid" group="1" size="0.038 0.038 0.032" pos="0 0 0.032" rgba="0.85 0.12 0.08 1"/>
      <geom name="Tomato_0_g1" type="cylinder" group="1" size="0.01 0.003" pos="0 0 0.064" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Egg_0" pos="2.0524 2.5427 0.7498" quat="0.85935 4e-05 -3e-05 -0.51139">
      <geom name="Egg_0_g0" type="ellipsoid" group="1" size="0.03 0.022 0.022" pos="0 0 0.022" rgba="0.95 0.9 0.8 1"/>
    </body>
    <body name="Plate_0" pos="0.1807 0.4064 0.9" quat="0.65935 0 0 0.75184">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.947 0.948 0.911 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.947 0.948 0.911 1"/>
    </body>
    <body name="DishSponge_0" pos="1.0196 0.2201 0.9" quat="0.88832 0 0 0.45923">
      <geom name="DishSponge_0_g0" type="box" group="1" size="0.05 0.035 0.012" pos="0 0 0.012" rgba="0.95 0.85 0.25 1"/>
      <geom name="DishSponge_0_g1" type="box" group="1" size="0.05 0.035 0.005" pos="0 0 0.029" rgba="0.25 0.55 0.3 1"/>
    </body>
    <body name="PepperShaker_0" pos="1.1371 0.3273 0.9" quat="0.64921 0 0 -0.76061">
      <geom name="PepperShaker_0_g0" type="cylinder" group="1" size="0.02 0.035" pos="0 0 0.035" rgba="0.85 0.9 0.93 1"/>
      <geom name="PepperShaker_0_g1" type="cylinder" group="1" size="0.021 0.012" pos="0 0 0.08" rgba="0.68 0.7 0.73 1"/>
      <geom name="PepperShaker_0_g2" type="cylinder" group="1" size="0.017 0.025" pos="0 0 0.03" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="WineBottle_0" pos="2.5627 2.544 0.75" quat="0.16534 0 0 0.98624">
      <geom name="WineBottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="wine_bottle" rgba="0.108 0.269 0.091 1"/>
      <geom name="WineBottle_0_g1" type="cylinder" group="1" size="0.038 0.04" pos="0 0 0.12" rgba="0.92 0.88 0.75 1"/>
    </body>
    <body name="Pot_0" pos="2.6521 0.3576 0.892" quat="0.68184 -3e-05 3e-05 0.7315">
      <geom name="Pot_0_g0" type="mesh" group="1" pos="0 0 0" mesh="pot" rgba="0.176 0.162 0.2 1"/>
      <geom name="Pot_0_g1" type="box" group="1" size="0.04 0.012 0.008" pos="0.135 0 0.12" rgba="0.18 0.18 0.2 1"/>
      <geom name="Pot_0_g2" type="box" group="1" size="0.04 0.012 0.008" pos="-0.135 0 0.12" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Bowl_0" pos="2.1244 2.7551 0.75" quat="0.58635 0.00013 -2e-05 0.81006">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.2 0.514 0.82 1"/>
    </body>
    <body name="CellPhone_0" pos="2.7858 0.1177 1.5109" quat="0.10875 0.00109 0.00016 0.99407">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.211 0.186 0.182 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="Ladle_0" pos="2.4882 3.0548 0.7494" quat="0.27307 -0.00197 -0.00047 -0.96199">
      <geom name="Ladle_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.546 0.381 0.199 1"/>
      <geom name="Ladle_0_g1" type="cylinder" group="1" size="0.04 0.02" pos="0.16 0 0.02" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="SaltShaker_0" pos="0.9112 0.238 0.9" quat="0.686 0 0 -0.72761">
      <geom name="SaltShaker_0_g0" type="cylinder" group="1" size="0.02 0.035" pos="0 0 0.035" rgba="0.85 0.9 0.93 1"/>
      <geom name="SaltShaker_0_g1" type="cylinder" group="1" size="0.021 0.012" pos="0 0 0.08" rgba="0.68 0.7 0.73 1"/>
      <geom name="SaltShaker_0_g2" type="cylinder" group="1" size="0.017 0.025" pos="0 0 0.03" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="Potato_0" pos="1.965 0.2997 0.8998" quat="0.14305 0.00016 0.00042 -0.98972">
      <geom name="Potato_0_g0" type="ellipsoid" group="1" size="0.055 0.035 0.03" pos="0 0 0.03" rgba="0.68 0.52 0.32 1"/>
    </body>
    <body name="Book_0" pos="0.9357 0.4657 0.9" quat="0.72559 -1e-05 1e-05 0.68813">
      <geom name="Book_0_g0" type="box" group="1" size="0.0749 0.1228 0.0134" pos="0 0 0.0134" rgba="0.274 0.665 0.339 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1178 0.0104" pos="0.0754 0 0.0134" rgba="0.95 0.93 0.85 1"/>
    </body>
  </worldbody>
</mujoco>
