<mujoco model="kitchen_train_09">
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
    <material name="wall" rgba="0.95 0.95 0.95 1"/>
    <material name="door" rgba="0.9 0.9 0.88 1"/>
    <mesh name="bottle" file="bottle.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="wine_bottle" file="wine_bottle.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.5 1.05 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.5 2.45 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.65 1.9 0.05" material="floor" pos="2.5 1.75 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.65 1.9 0.05" material="wall" pos="2.5 1.75 2.55"/>
    <geom name="shell_wall0_0" type="box" size="1.155 0.05 1.25" material="wall" pos="1.055 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_lintel0_0" type="box" size="0.45 0.05 0.225" material="wall" pos="2.66 -0.05 2.275" euler="0 0 0"/>
    <geom name="shell_door0_0" type="box" size="0.45 0.02 1.025" material="door" pos="2.66 -0.03 1.025" euler="0 0 0"/>
    <geom name="shell_handle0_0" type="box" size="0.06 0.02 0.012" pos="2.99 0.015 1" euler="0 0 0" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall0_1" type="box" size="0.995 0.05 1.25" material="wall" pos="4.105 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.85 0.05 1.25" material="wall" pos="5.05 1.75 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="2.6 0.05 1.25" material="wall" pos="2.5 3.55 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="1.85 0.05 1.25" material="wall" pos="-0.05 1.75 1.25" euler="0 0 -1.5708"/>
    <body name="Fridge_0" pos="0.36 0.35 0" quat="1 0 0 0">
      <geom name="Fridge_0_g0" type="box" group="1" size="0.36 0.34 0.89582" pos="0 0 0.89582" rgba="0.944 0.912 0.908 1"/>
      <geom name="Fridge_0_g1" type="box" group="1" size="0.35 0.004 0.006" pos="0 0.342 1.11081" rgba="0.18 0.18 0.2 1"/>
      <geom name="Fridge_0_g2" type="box" group="1" size="0.012 0.02 0.22" pos="0.29 0.36 1.43331" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fridge_0_g3" type="box" group="1" size="0.012 0.02 0.16" pos="0.29 0.36 0.80624" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Sink_0" pos="1.17 0.31 0" quat="1 0 0 0">
      <geom name="Sink_0_g0" type="box" group="1" size="0.44 0.27 0.42" pos="0 -0.03 0.44" rgba="0.76 0.682 0.487 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.45 0.3 0.02" pos="0 0 0.88" rgba="0.894 0.909 0.929 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.901" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.23 1" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.18 1.09" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="StoveBurner_0" pos="3.6 0.31 0" quat="1 0 0 0">
      <geom name="StoveBurner_0_g0" type="box" group="1" size="0.38 0.3 0.44" pos="0 0 0.44" rgba="0.931 0.933 0.89 1"/>
      <geom name="StoveBurner_0_g1" type="box" group="1" size="0.32 0.005 0.18" pos="0 0.304 0.45" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g2" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g3" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g4" type="cylinder" group="1" size="0.085 0.006" pos="0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g5" type="cylinder" group="1" size="0.085 0.006" pos="0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CounterTop_0" pos="4.68 0.6 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_0_g0" type="box" group="1" size="0.59 0.27 0.42" pos="0 -0.03 0.46" rgba="0.582 0.345 0.181 1"/>
      <geom name="CounterTop_0_g1" type="box" group="1" size="0.59 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_0_g2" type="box" group="1" size="0.6 0.3 0.02" pos="0 0 0.88" rgba="0.879 0.857 0.772 1"/>
      <geom name="CounterTop_0_g3" type="box" group="1" size="0.54 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_1" pos="4.68 1.6 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_1_g0" type="box" group="1" size="0.39 0.27 0.42" pos="0 -0.03 0.46" rgba="0.439 0.28 0.197 1"/>
      <geom name="CounterTop_1_g1" type="box" group="1" size="0.39 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_1_g2" type="box" group="1" size="0.4 0.3 0.02" pos="0 0 0.88" rgba="0.271 0.289 0.366 1"/>
      <geom name="CounterTop_1_g3" type="box" group="1" size="0.34 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_2" pos="4.68 2.6 0" quat="0.70711 0 0 0.70711">
      <geom name="CounterTop_2_g0" type="box" group="1" size="0.59 0.27 0.42" pos="0 -0.03 0.46" rgba="0.761 0.657 0.475 1"/>
      <geom name="CounterTop_2_g1" type="box" group="1" size="0.59 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_2_g2" type="box" group="1" size="0.6 0.3 0.02" pos="0 0 0.88" rgba="0.824 0.837 0.831 1"/>
      <geom name="CounterTop_2_g3" type="box" group="1" size="0.54 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_3" pos="3.85 3.18 0" quat="0 0 0 -1">
      <geom name="CounterTop_3_g0" type="box" group="1" size="0.49 0.27 0.42" pos="0 -0.03 0.46" rgba="0.426 0.302 0.195 1"/>
      <geom name="CounterTop_3_g1" type="box" group="1" size="0.49 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_3_g2" type="box" group="1" size="0.5 0.3 0.02" pos="0 0 0.88" rgba="0.602 0.608 0.507 1"/>
      <geom name="CounterTop_3_g3" type="box" group="1" size="0.44 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_0" pos="1.17 0 1.45" quat="1 0 0 0">
      <geom name="Cabinet_0_g0" type="box" group="1" size="0.45 0.17 0.33" pos="0 0 0.33" rgba="0.744 0.652 0.478 1"/>
      <geom name="Cabinet_0_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_0_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_0_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_1" pos="5 1.6 1.45" quat="0.70711 0 0 0.70711">
      <geom name="Cabinet_1_g0" type="box" group="1" size="0.4 0.17 0.33" pos="0 0 0.33" rgba="0.56 0.38 0.21 1"/>
      <geom name="Cabinet_1_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_1_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_1_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="DiningTable_0" pos="1.6742 2.1097 0" quat="0 0 0 1">
      <geom name="DiningTable_0_g0" type="box" group="1" size="0.627 0.375 0.025" pos="0 0 0.725" rgba="0.688 0.495 0.356 1"/>
      <geom name="DiningTable_0_g1" type="box" group="1" size="0.025 0.025 0.35" pos="-0.567 -0.315 0.35" rgba="0.688 0.495 0.356 1"/>
      <geom name="DiningTable_0_g2" type="box" group="1" size="0.025 0.025 0.35" pos="-0.567 0.315 0.35" rgba="0.688 0.495 0.356 1"/>
      <geom name="DiningTable_0_g3" type="box" group="1" size="0.025 0.025 0.35" pos="0.567 -0.315 0.35" rgba="0.688 0.495 0.356 1"/>
      <geom name="DiningTable_0_g4" type="box" group="1" size="0.025 0.025 0.35" pos="0.567 0.315 0.35" rgba="0.688 0.495 0.356 1"/>
    </body>
    <body name="Chair_0" pos="2.5412 2.1097 0" quat="0.70711 0 0 0.70711">
      <geom name="Chair_0_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.665 0.51 0.316 1"/>
      <geom name="Chair_0_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.665 0.51 0.316 1"/>
      <geom name="Chair_0_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.665 0.51 0.316 1"/>
      <geom name="Chair_0_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.665 0.51 0.316 1"/>
      <geom name="Chair_0_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.665 0.51 0.316 1"/>
      <geom name="Chair_0_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.665 0.51 0.316 1"/>
    </body>
    <body name="Chair_1" pos="1.6742 1.4947 0" quat="-1 0 0 0">
      <geom name="Chair_1_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.561 0.355 0.21 1"/>
      <geom name="Chair_1_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.561 0.355 0.21 1"/>
      <geom name="Chair_1_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.561 0.355 0.21 1"/>
      <geom name="Chair_1_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.561 0.355 0.21 1"/>
      <geom name="Chair_1_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.561 0.355 0.21 1"/>
      <geom name="Chair_1_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.561 0.355 0.21 1"/>
    </body>
    <body name="Chair_2" pos="0.8072 2.1097 0" quat="-0.70711 0 0 0.70711">
      <geom name="Chair_2_g0" type="box" group="1" size="0.22 0.22 0.025" pos="0 0 0.46" rgba="0.537 0.366 0.248 1"/>
      <geom name="Chair_2_g1" type="box" group="1" size="0.22 0.02 0.22" pos="0 -0.2 0.7" rgba="0.537 0.366 0.248 1"/>
      <geom name="Chair_2_g2" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 -0.19 0.2175" rgba="0.537 0.366 0.248 1"/>
      <geom name="Chair_2_g3" type="box" group="1" size="0.02 0.02 0.2175" pos="-0.19 0.19 0.2175" rgba="0.537 0.366 0.248 1"/>
      <geom name="Chair_2_g4" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 -0.19 0.2175" rgba="0.537 0.366 0.248 1"/>
      <geom name="Chair_2_g5" type="box" group="1" size="0.02 0.02 0.2175" pos="0.19 0.19 0.2175" rgba="0.537 0.366 0.248 1"/>
    </body>
    <body name="GarbageCan_0" pos="4.1454 0.17 0" quat="1 0 0 0">
      <geom name="GarbageCan_0_g0" type="cylinder" group="1" size="0.15 0.17" pos="0 0 0.17" rgba="0.71 0.675 0.762 1"/>
      <geom name="GarbageCan_0_g1" type="cylinder" group="1" size="0.16 0.012" pos="0 0 0.34" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Shelf_0" pos="4.367 0 1.5591" quat="1 0 0 0">
      <geom name="Shelf_0_g0" type="box" group="1" size="0.4 0.12 0.015" pos="0 0 0.015" rgba="0.797 0.624 0.465 1"/>
      <geom name="Shelf_0_g1" type="box" group="1" size="0.01 0.1 0.05" pos="-0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
      <geom name="Shelf_0_g2" type="box" group="1" size="0.01 0.1 0.05" pos="0.32 0 -0.05" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Window_0" pos="2.855 3.5 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.555 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.505 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.595 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="3.31 0 1.1" quat="1 0 0 0">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Toaster_0" pos="4.5843 0.2999 0.9" quat="0.92305 0 0 0.38467">
      <geom name="Toaster_0_g0" type="box" group="1" size="0.14 0.085 0.095" pos="0 0 0.1" rgba="0.219 0.184 0.181 1"/>
      <geom name="Toaster_0_g1" type="box" group="1" size="0.1 0.016 0.004" pos="0 -0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g2" type="box" group="1" size="0.1 0.016 0.004" pos="0 0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g3" type="box" group="1" size="0.012 0.02 0.03" pos="0.153 0 0.15" rgba="0.18 0.18 0.2 1"/>
      <geom name="Toaster_0_g4" type="box" group="1" size="0.12 0.07 0.005" pos="0 0 0.005" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CoffeeMachine_0" pos="4.7613 0.9369 0.9" quat="0.81618 0 0 -0.5778">
      <geom name="CoffeeMachine_0_g0" type="box" group="1" size="0.12 0.14 0.015" pos="0 0 0.015" rgba="0.085 0.043 0.075 1"/>
      <geom name="CoffeeMachine_0_g1" type="box" group="1" size="0.12 0.05 0.17" pos="0 -0.09 0.17" rgba="0.085 0.043 0.075 1"/>
      <geom name="CoffeeMachine_0_g2" type="box" group="1" size="0.12 0.14 0.04" pos="0 0 0.34" rgba="0.085 0.043 0.075 1"/>
      <geom name="CoffeeMachine_0_g3" type="cylinder" group="1" size="0.06 0.07" pos="0 0.04 0.1" rgba="0.25 0.15 0.1 1"/>
      <geom name="CoffeeMachine_0_g4" type="cylinder" group="1" size="0.062 0.01" pos="0 0.04 0.17" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Microwave_0" pos="4.6833 1.4379 0.9" quat="0.99995 0 0 -0.00993">
      <geom name="Microwave_0_g0" type="box" group="1" size="0.25 0.18 0.15" pos="0 0 0.15" rgba="0.675 0.709 0.742 1"/>
      <geom name="Microwave_0_g1" type="box" group="1" size="0.15 0.004 0.1" pos="-0.05 0.182 0.15" rgba="0.07 0.07 0.08 1"/>
      <geom name="Microwave_0_g2" type="box" group="1" size="0.04 0.004 0.1" pos="0.19 0.182 0.15" rgba="0.4 0.42 0.45 1"/>
    </body>
    <body name="Bread_0" pos="3.4901 0.2698 0.892" quat="0.83324 -9e-05 0.00023 -0.55291">
      <geom name="Bread_0_g0" type="box" group="1" size="0.13 0.06 0.04" pos="0 0 0.04" rgba="0.753 0.483 0.195 1"/>
      <geom name="Bread_0_g1" type="ellipsoid" group="1" size="0.13 0.06 0.035" pos="0 0 0.075" rgba="0.753 0.483 0.195 1"/>
      <geom name="Bread_0_g2" type="box" group="1" size="0.002 0.055 0.05" pos="0.131 0 0.055" rgba="0.95 0.88 0.7 1"/>
    </body>
    <body name="Mug_0" pos="4.6553 2.2907 0.9" quat="0.2884 6e-05 2e-05 -0.95751">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.859 0.211 0.203 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.859 0.211 0.203 1"/>
    </body>
    <body name="Apple_0" pos="3.7324 0.4947 0.8921" quat="0.34572 0.05131 0.01894 -0.93674">
      <geom name="Apple_0_g0" type="sphere" group="1" size="0.04" pos="0 0 0.04" rgba="0.845 0.26 0.119 1"/>
      <geom name="Apple_0_g1" type="cylinder" group="1" size="0.004 0.01" pos="0 0 0.085" rgba="0.35 0.22 0.1 1"/>
      <geom name="Apple_0_g2" type="ellipsoid" group="1" size="0.012 0.006 0.003" pos="0.01 0 0.088" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Spatula_0" pos="3.6898 3.2587 0.899" quat="0.9405 3e-05 0.0001 -0.33978">
      <geom name="Spatula_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.572 0.42 0.191 1"/>
      <geom name="Spatula_0_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
    <body name="Fork_0" pos="3.7695 0.3311 0.8799" quat="0.10745 0.00025 3e-05 -0.99421">
      <geom name="Fork_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fork_0_g1" type="box" group="1" size="0.03 0.012 0.002" pos="0.075 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Bottle_0" pos="1.8624 2.4091 0.75" quat="0.9796 0.00019 -0.00021 -0.20094">
      <geom name="Bottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bottle" rgba="0.958 0.955 0.925 1"/>
      <geom name="Bottle_0_g1" type="cylinder" group="1" size="0.013 0.012" pos="0 0 0.25" rgba="0.905 0.52 0.141 1"/>
    </body>
    <body name="Ladle_0" pos="1.5194 2.1864 0.7494" quat="0.97857 0.00033 -0.002 0.2059">
      <geom name="Ladle_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.573 0.347 0.21 1"/>
      <geom name="Ladle_0_g1" type="cylinder" group="1" size="0.04 0.02" pos="0.16 0 0.02" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="WineBottle_0" pos="4.7698 2.4702 0.9" quat="0.694 0 0 0.71998">
      <geom name="WineBottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="wine_bottle" rgba="0.287 0.115 0.068 1"/>
      <geom name="WineBottle_0_g1" type="cylinder" group="1" size="0.038 0.04" pos="0 0 0.12" rgba="0.92 0.88 0.75 1"/>
    </body>
    <body name="Cup_0" pos="4.6043 2.7981 0.9" quat="0.86327 6e-05 1e-05 0.50474">
      <geom name="Cup_0_g0" type="cylinder" group="1" size="0.035 0.055" pos="0 0 0.055" rgba="0.939 0.462 0.187 1"/>
      <geom name="Cup_0_g1" type="cylinder" group="1" size="0.03 0.001" pos="0 0 0.1105" rgba="0.8 0.85 0.9 1"/>
    </body>
    <body name="Lettuce_0" pos="4.766 2.9945 0.8998" quat="0.47679 0 0 -0.87902">
      <geom name="Lettuce_0_g0" type="sphere" group="1" size="0.075" pos="0 0 0.075" rgba="0.45 0.72 0.3 1"/>
      <geom name="Lettuce_0_g1" type="ellipsoid" group="1" size="0.085 0.085 0.05" pos="0 0 0.06" rgba="0.3 0.6 0.22 1"/>
    </body>
    <body name="Tomato_0" pos="1.1893 1.9224 0.7498" quat="0.15945 -1e-05 -2e-05 0.98721">
      <geom name="Tomato_0_g0" type="ellipsoid" group="1" size="0.038 0.038 0.032" pos="0 0 0.032" rgba="0.85 0.12 0.08 1"/>
      <geom name="Tomato_0_g1" type="cylinder" group="1" size="0.01 0.003" pos="0 0 0.064" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="PaperTowelRoll_0" pos="1.2116 2.3474 0.75" quat="0.00424 -1e-05 0 -0.99999">
      <geom name="PaperTowelRoll_0_g0" type="cylinder" group="1" size="0.06 0.11" pos="0 0 0.11" rgba="0.93 0.93 0.91 1"/>
      <geom name="PaperTowelRoll_0_g1" type="cylinder" group="1" size="0.02 0.111" pos="0 0 0.111" rgba="0.6 0.5 0.38 1"/>
      <geom name="PaperTowelRoll_0_g2" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Potato_0" pos="4.6865 2.1582 0.8998" quat="0.99992 -0.00027 4e-05 -0.01246">
      <geom name="Potato_0_g0" type="ellipsoid" group="1" size="0.055 0.035 0.03" pos="0 0 0.03" rgba="0.68 0.52 0.32 1"/>
    </body>
    <body name="PepperShaker_0" pos="1.1601 2.0118 0.75" quat="0.99987 -0.00012 -3e-05 -0.01625">
      <geom name="PepperShaker_0_g0" type="cylinder" group="1" size="0.02 0.035" pos="0 0 0.035" rgba="0.85 0.9 0.93 1"/>
      <geom name="PepperShaker_0_g1" type="cylinder" group="1" size="0.021 0.012" pos="0 0 0.08" rgba="0.68 0.7 0.73 1"/>
      <geom name="PepperShaker_0_g2" type="cylinder" group="1" size="0.017 0.025" pos="0 0 0.03" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="Spoon_0" pos="4.0785 3.296 0.9" quat="0.87428 3e-05 7e-05 -0.48542">
      <geom name="Spoon_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="Spoon_0_g1" type="ellipsoid" group="1" size="0.03 0.018 0.004" pos="0.08 0 0.004" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Plate_0" pos="2.0057 2.0902 0.75" quat="0.40802 0 0 0.91297">
      <geom name="Plate_0_g0" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.72 0.786 0.914 1"/>
      <geom name="Plate_0_g1" type="cylinder" group="1" size="0.12 0.004" pos="0 0 0.013" rgba="0.72 0.786 0.914 1"/>
    </body>
    <body name="HousePlant_0" pos="1.4987 1.9117 0.75" quat="0.56271 -2e-05 4e-05 0.82665">
      <geom name="HousePlant_0_g0" type="cylinder" group="1" size="0.06 0.05" pos="0 0 0.05" rgba="0.924 0.916 0.935 1"/>
      <geom name="HousePlant_0_g1" type="sphere" group="1" size="0.09" pos="0 0 0.17" rgba="0.202 0.516 0.201 1"/>
    </body>
    <body name="Knife_0" pos="4.5035 2.4922 0.8999" quat="0.98374 5e-05 0.00028 -0.17961">
      <geom name="Knife_0_g0" type="box" group="1" size="0.06 0.008 0.006" pos="-0.02 0 0.006" rgba="0.07 0.07 0.08 1"/>
      <geom name="Knife_0_g1" type="box" group="1" size="0.07 0.013 0.002" pos="0.1 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Egg_0" pos="2.0462 2.4145 0.7498" quat="0.83513 -0.00024 0.00015 -0.55006">
      <geom name="Egg_0_g0" type="ellipsoid" group="1" size="0.03 0.022 0.022" pos="0 0 0.022" rgba="0.95 0.9 0.8 1"/>
    </body>
    <body name="Mug_1" pos="4.5309 2.0953 0.9" quat="0.81648 0 0.00012 0.57738">
      <geom name="Mug_1_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.182 0.194 0.176 1"/>
      <geom name="Mug_1_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_1_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.182 0.194 0.176 1"/>
    </body>
  </worldbody>
</mujoco>
