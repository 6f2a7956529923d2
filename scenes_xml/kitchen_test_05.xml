<mujoco model="kitchen_test_05">
  <compiler meshdir="meshes" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="640" offheight="640"/>
    <quality offsamples="0" numslices="12" numstacks="6" numquads="1"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.9 0.88 0.84" rgb2="0.35 0.35 0.37" width="64" height="64"/>
    <material name="floor" texture="floor" texrepeat="2 2" texuniform="true"/>
    <material name="wall" rgba="0.9 0.85 0.78 1"/>
    <material name="door" rgba="0.4 0.28 0.18 1"/>
    <mesh name="bowl" file="bowl.obj"/>
    <mesh name="mug_handle" file="mug_handle.obj"/>
    <mesh name="pot" file="pot.obj"/>
    <mesh name="wine_bottle" file="wine_bottle.obj"/>
  </asset>
  <worldbody>
    <light name="shell_light0" directional="false" castshadow="false" pos="1.35 1.125 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <light name="shell_light1" directional="false" castshadow="false" pos="3.15 2.625 2.4" dir="0 0 -1" attenuation="1 0 0" diffuse="0.45 0.45 0.42" specular="0.05 0.05 0.05"/>
    <geom name="shell_floor" type="box" size="2.4 2.025 0.05" material="floor" pos="2.25 1.875 -0.05"/>
    <geom name="shell_ceiling" type="box" size="2.4 2.025 0.05" material="wall" pos="2.25 1.875 2.55"/>
    <geom name="shell_wall0_0" type="box" size="2.35 0.05 1.25" material="wall" pos="2.25 -0.05 1.25" euler="0 0 0"/>
    <geom name="shell_wall1_0" type="box" size="1.475 0.05 1.25" material="wall" pos="4.55 1.375 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall2_0" type="box" size="0.8 0.05 1.25" material="wall" pos="3.8 2.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall3_0" type="box" size="0.55 0.05 1.25" material="wall" pos="3.05 3.3 1.25" euler="0 0 1.5708"/>
    <geom name="shell_wall4_0" type="box" size="1.6 0.05 1.25" material="wall" pos="1.5 3.8 1.25" euler="0 0 -3.14159"/>
    <geom name="shell_wall5_0" type="box" size="0.22 0.05 1.25" material="wall" pos="-0.05 3.63 1.25" euler="0 0 -1.5708"/>
    <geom name="shell_lintel5_0" type="box" size="0.45 0.05 0.225" material="wall" pos="-0.05 2.96 2.275" euler="0 0 -1.5708"/>
    <geom name="shell_door5_0" type="box" size="0.45 0.02 1.025" material="door" pos="-0.03 2.96 1.025" euler="0 0 -1.5708"/>
    <geom name="shell_handle5_0" type="box" size="0.06 0.02 0.012" pos="0.015 2.63 1" euler="0 0 -1.5708" rgba="0.75 0.75 0.7 1"/>
    <geom name="shell_wall5_1" type="box" size="1.305 0.05 1.25" material="wall" pos="-0.05 1.205 1.25" euler="0 0 -1.5708"/>
    <body name="CounterTop_0" pos="0.7 0.32 0" quat="1 0 0 0">
      <geom name="CounterTop_0_g0" type="box" group="1" size="0.69 0.27 0.42" pos="0 -0.03 0.46" rgba="0.574 0.364 0.227 1"/>
      <geom name="CounterTop_0_g1" type="box" group="1" size="0.69 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_0_g2" type="box" group="1" size="0.7 0.3 0.02" pos="0 0 0.88" rgba="0.926 0.936 0.965 1"/>
      <geom name="CounterTop_0_g3" type="box" group="1" size="0.64 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_1" pos="2.15 0.32 0" quat="1 0 0 0">
      <geom name="CounterTop_1_g0" type="box" group="1" size="0.69 0.27 0.42" pos="0 -0.03 0.46" rgba="0.515 0.415 0.221 1"/>
      <geom name="CounterTop_1_g1" type="box" group="1" size="0.69 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_1_g2" type="box" group="1" size="0.7 0.3 0.02" pos="0 0 0.88" rgba="0.914 0.933 0.943 1"/>
      <geom name="CounterTop_1_g3" type="box" group="1" size="0.64 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="CounterTop_2" pos="3.45 0.32 0" quat="1 0 0 0">
      <geom name="CounterTop_2_g0" type="box" group="1" size="0.59 0.27 0.42" pos="0 -0.03 0.46" rgba="0.442 0.284 0.154 1"/>
      <geom name="CounterTop_2_g1" type="box" group="1" size="0.59 0.26 0.04" pos="0 -0.05 0.04" rgba="0.18 0.18 0.2 1"/>
      <geom name="CounterTop_2_g2" type="box" group="1" size="0.6 0.3 0.02" pos="0 0 0.88" rgba="0.324 0.318 0.303 1"/>
      <geom name="CounterTop_2_g3" type="box" group="1" size="0.54 0.01 0.008" pos="0 0.28 0.8" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="StoveBurner_0" pos="4.19 1.03 0" quat="0.70711 0 0 0.70711">
      <geom name="StoveBurner_0_g0" type="box" group="1" size="0.38 0.3 0.44" pos="0 0 0.44" rgba="0.947 0.915 0.93 1"/>
      <geom name="StoveBurner_0_g1" type="box" group="1" size="0.32 0.005 0.18" pos="0 0.304 0.45" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g2" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g3" type="cylinder" group="1" size="0.085 0.006" pos="-0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g4" type="cylinder" group="1" size="0.085 0.006" pos="0.18 -0.12 0.886" rgba="0.07 0.07 0.08 1"/>
      <geom name="StoveBurner_0_g5" type="cylinder" group="1" size="0.085 0.006" pos="0.18 0.12 0.886" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Sink_0" pos="4.19 1.86 0" quat="0.70711 0 0 0.70711">
      <geom name="Sink_0_g0" type="box" group="1" size="0.44 0.27 0.42" pos="0 -0.03 0.44" rgba="0.546 0.38 0.231 1"/>
      <geom name="Sink_0_g1" type="box" group="1" size="0.45 0.3 0.02" pos="0 0 0.88" rgba="0.643 0.584 0.515 1"/>
      <geom name="Sink_0_g2" type="box" group="1" size="0.22 0.16 0.004" pos="0 0.02 0.901" rgba="0.55 0.57 0.6 1"/>
      <geom name="Sink_0_g3" type="cylinder" group="1" size="0.015 0.1" pos="0 -0.23 1" rgba="0.68 0.7 0.73 1"/>
      <geom name="Sink_0_g4" type="box" group="1" size="0.012 0.06 0.012" pos="0 -0.18 1.09" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Fridge_0" pos="3.49 2.4 0" quat="0 0 0 -1">
      <geom name="Fridge_0_g0" type="box" group="1" size="0.36 0.34 0.90461" pos="0 0 0.90461" rgba="0.847 0.86 0.827 1"/>
      <geom name="Fridge_0_g1" type="box" group="1" size="0.35 0.004 0.006" pos="0 0.342 1.12172" rgba="0.18 0.18 0.2 1"/>
      <geom name="Fridge_0_g2" type="box" group="1" size="0.012 0.02 0.22" pos="0.29 0.36 1.44738" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fridge_0_g3" type="box" group="1" size="0.012 0.02 0.16" pos="0.29 0.36 0.81415" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Cabinet_0" pos="4.5 1.86 1.45" quat="0.70711 0 0 0.70711">
      <geom name="Cabinet_0_g0" type="box" group="1" size="0.45 0.17 0.33" pos="0 0 0.33" rgba="0.796 0.685 0.522 1"/>
      <geom name="Cabinet_0_g1" type="box" group="1" size="0.004 0.004 0.31" pos="0 0.172 0.33" rgba="0.18 0.18 0.2 1"/>
      <geom name="Cabinet_0_g2" type="box" group="1" size="0.01 0.015 0.06" pos="-0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
      <geom name="Cabinet_0_g3" type="box" group="1" size="0.01 0.015 0.06" pos="0.05 0.182 0.12" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Window_0" pos="1.925 3.75 0.95" quat="0 0 0 -1">
      <geom name="Window_0_g0" type="box" group="1" size="0.375 0.02 0.525" pos="0 0 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g1" type="box" group="1" size="0.325 0.004 0.475" pos="0 0.021 0.525" rgba="0.62 0.78 0.92 1"/>
      <geom name="Window_0_g2" type="box" group="1" size="0.015 0.006 0.475" pos="0 0.026 0.525" rgba="0.93 0.93 0.91 1"/>
      <geom name="Window_0_g3" type="box" group="1" size="0.415 0.06 0.02" pos="0 0.04 0" rgba="0.93 0.93 0.91 1"/>
    </body>
    <body name="LightSwitch_0" pos="0 2.31 1.1" quat="0.70711 0 0 -0.70711">
      <geom name="LightSwitch_0_g0" type="box" group="1" size="0.04 0.006 0.06" pos="0 0.006 0.06" rgba="0.93 0.93 0.91 1"/>
      <geom name="LightSwitch_0_g1" type="box" group="1" size="0.012 0.006 0.02" pos="0 0.016 0.06" rgba="0.8 0.8 0.78 1"/>
    </body>
    <body name="Toaster_0" pos="3.8635 0.2545 0.9" quat="0.78619 0 0 -0.61798">
      <geom name="Toaster_0_g0" type="box" group="1" size="0.14 0.085 0.095" pos="0 0 0.1" rgba="0.893 0.911 0.929 1"/>
      <geom name="Toaster_0_g1" type="box" group="1" size="0.1 0.016 0.004" pos="0 -0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g2" type="box" group="1" size="0.1 0.016 0.004" pos="0 0.032 0.197" rgba="0.07 0.07 0.08 1"/>
      <geom name="Toaster_0_g3" type="box" group="1" size="0.012 0.02 0.03" pos="0.153 0 0.15" rgba="0.18 0.18 0.2 1"/>
      <geom name="Toaster_0_g4" type="box" group="1" size="0.12 0.07 0.005" pos="0 0 0.005" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="CoffeeMachine_0" pos="0.2523 0.3921 0.9" quat="0.15772 0 -1e-05 0.98748">
      <geom name="CoffeeMachine_0_g0" type="box" group="1" size="0.12 0.14 0.015" pos="0 0 0.015" rgba="0.644 0.721 0.695 1"/>
      <geom name="CoffeeMachine_0_g1" type="box" group="1" size="0.12 0.05 0.17" pos="0 -0.09 0.17" rgba="0.644 0.721 0.695 1"/>
      <geom name="CoffeeMachine_0_g2" type="box" group="1" size="0.12 0.14 0.04" pos="0 0 0.34" rgba="0.644 0.721 0.695 1"/>
      <geom name="CoffeeMachine_0_g3" type="cylinder" group="1" size="0.06 0.07" pos="0 0.04 0.1" rgba="0.25 0.15 0.1 1"/>
      <geom name="CoffeeMachine_0_g4" type="cylinder" group="1" size="0.062 0.01" pos="0 0.04 0.17" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="Microwave_0" pos="2.5008 0.3708 0.9" quat="0.06504 0 0 -0.99788">
      <geom name="Microwave_0_g0" type="box" group="1" size="0.25 0.18 0.15" pos="0 0 0.15" rgba="0.195 0.165 0.213 1"/>
      <geom name="Microwave_0_g1" type="box" group="1" size="0.15 0.004 0.1" pos="-0.05 0.182 0.15" rgba="0.07 0.07 0.08 1"/>
      <geom name="Microwave_0_g2" type="box" group="1" size="0.04 0.004 0.1" pos="0.19 0.182 0.15" rgba="0.4 0.42 0.45 1"/>
    </body>
    <body name="Bread_0" pos="3.5207 0.1785 0.9" quat="0.22615 0 0 -0.97409">
      <geom name="Bread_0_g0" type="box" group="1" size="0.13 0.06 0.04" pos="0 0 0.04" rgba="0.757 0.5 0.177 1"/>
      <geom name="Bread_0_g1" type="ellipsoid" group="1" size="0.13 0.06 0.035" pos="0 0 0.075" rgba="0.757 0.5 0.177 1"/>
      <geom name="Bread_0_g2" type="box" group="1" size="0.002 0.055 0.05" pos="0.131 0 0.055" rgba="0.95 0.88 0.7 1"/>
    </body>
    <body name="Mug_0" pos="1.2557 0.4845 0.9" quat="0.64878 7e-05 0.00014 -0.76098">
      <geom name="Mug_0_g0" type="cylinder" group="1" size="0.04 0.05" pos="0 0 0.05" rgba="0.935 0.969 0.938 1"/>
      <geom name="Mug_0_g1" type="cylinder" group="1" size="0.034 0.001" pos="0 0 0.1005" rgba="0.25 0.14 0.08 1"/>
      <geom name="Mug_0_g2" type="mesh" group="1" pos="0.045 0 0.05" mesh="mug_handle" rgba="0.935 0.969 0.938 1"/>
    </body>
    <body name="Apple_0" pos="1.678 0.1448 0.9001" quat="0.17519 0.05385 0.0096 -0.98301">
      <geom name="Apple_0_g0" type="sphere" group="1" size="0.04" pos="0 0 0.04" rgba="0.761 0.117 0.085 1"/>
      <geom name="Apple_0_g1" type="cylinder" group="1" size="0.004 0.01" pos="0 0 0.085" rgba="0.35 0.22 0.1 1"/>
      <geom name="Apple_0_g2" type="ellipsoid" group="1" size="0.012 0.006 0.003" pos="0.01 0 0.088" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Spatula_0" pos="3.3908 0.4126 0.899" quat="0.40481 -9e-05 4e-05 0.9144">
      <geom name="Spatula_0_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.767 0.21 0.238 1"/>
      <geom name="Spatula_0_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
    <body name="Knife_0" pos="3.1241 0.257 0.8999" quat="0.12265 0.00028 3e-05 -0.99245">
      <geom name="Knife_0_g0" type="box" group="1" size="0.06 0.008 0.006" pos="-0.02 0 0.006" rgba="0.07 0.07 0.08 1"/>
      <geom name="Knife_0_g1" type="box" group="1" size="0.07 0.013 0.002" pos="0.1 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Tomato_0" pos="4.2496 0.7546 0.8799" quat="0.4347 -0.00271 -0.02312 0.90027">
      <geom name="Tomato_0_g0" type="ellipsoid" group="1" size="0.038 0.038 0.032" pos="0 0 0.032" rgba="0.85 0.12 0.08 1"/>
      <geom name="Tomato_0_g1" type="cylinder" group="1" size="0.01 0.003" pos="0 0 0.064" rgba="0.2 0.5 0.15 1"/>
    </body>
    <body name="Pot_0" pos="0.6736 0.3781 0.9" quat="0.77303 4e-05 2e-05 0.63436">
      <geom name="Pot_0_g0" type="mesh" group="1" pos="0 0 0" mesh="pot" rgba="0.209 0.171 0.186 1"/>
      <geom name="Pot_0_g1" type="box" group="1" size="0.04 0.012 0.008" pos="0.135 0 0.12" rgba="0.18 0.18 0.2 1"/>
      <geom name="Pot_0_g2" type="box" group="1" size="0.04 0.012 0.008" pos="-0.135 0 0.12" rgba="0.18 0.18 0.2 1"/>
    </body>
    <body name="PaperTowelRoll_0" pos="1.9849 0.3532 0.9" quat="0.28405 1e-05 0 0.95881">
      <geom name="PaperTowelRoll_0_g0" type="cylinder" group="1" size="0.06 0.11" pos="0 0 0.11" rgba="0.93 0.93 0.91 1"/>
      <geom name="PaperTowelRoll_0_g1" type="cylinder" group="1" size="0.02 0.111" pos="0 0 0.111" rgba="0.6 0.5 0.38 1"/>
      <geom name="PaperTowelRoll_0_g2" type="cylinder" group="1" size="0.08 0.005" pos="0 0 0.005" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Pan_0" pos="4.247 0.9855 0.8877" quat="0.67503 -0.02843 0.01661 0.73705">
      <geom name="Pan_0_g0" type="cylinder" group="1" size="0.12 0.022" pos="0 0 0.022" rgba="0.681 0.72 0.761 1"/>
      <geom name="Pan_0_g1" type="cylinder" group="1" size="0.108 0.001" pos="0 0 0.0445" rgba="0.18 0.18 0.2 1"/>
      <geom name="Pan_0_g2" type="box" group="1" size="0.09 0.012 0.008" pos="0.2 0 0.035" rgba="0.07 0.07 0.08 1"/>
    </body>
    <body name="CellPhone_0" pos="0.9145 0.2965 0.9" quat="0.42909 0 0 -0.90326">
      <geom name="CellPhone_0_g0" type="box" group="1" size="0.036 0.075 0.004" pos="0 0 0.004" rgba="0.097 0.092 0.064 1"/>
      <geom name="CellPhone_0_g1" type="box" group="1" size="0.032 0.067 0.0005" pos="0 0 0.0085" rgba="0.1 0.15 0.25 1"/>
    </body>
    <body name="WineBottle_0" pos="0.2726 0.1219 0.9" quat="0.44531 0 0 0.89538">
      <geom name="WineBottle_0_g0" type="mesh" group="1" pos="0 0 0" mesh="wine_bottle" rgba="0.079 0.274 0.092 1"/>
      <geom name="WineBottle_0_g1" type="cylinder" group="1" size="0.038 0.04" pos="0 0 0.12" rgba="0.92 0.88 0.75 1"/>
    </body>
    <body name="Bowl_0" pos="3.1172 0.4533 0.9" quat="0.68066 -5e-05 -0.00013 -0.7326">
      <geom name="Bowl_0_g0" type="mesh" group="1" pos="0 0 0" mesh="bowl" rgba="0.225 0.588 0.877 1"/>
    </body>
    <body name="Book_0" pos="1.0368 0.4799 0.9" quat="0.69872 1e-05 1e-05 -0.71539">
      <geom name="Book_0_g0" type="box" group="1" size="0.081 0.1091 0.0144" pos="0 0 0.0144" rgba="0.624 0.337 0.661 1"/>
      <geom name="Book_0_g1" type="box" group="1" size="0.003 0.1041 0.0114" pos="0.0815 0 0.0144" rgba="0.95 0.93 0.85 1"/>
    </body>
    <body name="Fork_0" pos="3.9976 1.5473 0.8999" quat="0.63691 0.0002 0.00016 -0.77094">
      <geom name="Fork_0_g0" type="box" group="1" size="0.045 0.008 0.006" pos="-0.02 0 0.006" rgba="0.68 0.7 0.73 1"/>
      <geom name="Fork_0_g1" type="box" group="1" size="0.03 0.012 0.002" pos="0.075 0 0.003" rgba="0.68 0.7 0.73 1"/>
    </body>
    <body name="Spatula_1" pos="4.1307 2.2186 0.899" quat="0.0363 0.0001 0 -0.99934">
      <geom name="Spatula_1_g0" type="box" group="1" size="0.11 0.012 0.007" pos="0 0 0.008" rgba="0.823 0.183 0.213 1"/>
      <geom name="Spatula_1_g1" type="box" group="1" size="0.04 0.035 0.004" pos="0.15 0 0.006" rgba="0.15 0.15 0.15 1"/>
    </body>
  </worldbody>
</mujoco>
